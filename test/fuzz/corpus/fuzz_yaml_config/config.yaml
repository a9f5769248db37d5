local: odom.tum
global: mocap.tum
time-offset-search: [-1.5, 2.5]
json: true
