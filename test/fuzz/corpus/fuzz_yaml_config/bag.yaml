bag: run.bag
local-topic: /odom
