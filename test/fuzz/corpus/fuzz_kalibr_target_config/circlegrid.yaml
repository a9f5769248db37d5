target_type: 'circlegrid' #gridtype
targetCols: 6             #number of circles (cols)
targetRows: 7             #number of circles (rows)
spacingMeters: 0.02       #distance between circles [m]
asymmetricGrid: False     #use asymmetric grid (opencv) [bool]
