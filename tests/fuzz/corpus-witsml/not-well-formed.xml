<?xml version="1.0"?>
<trajectorys>
 <trajectory uid="t1">
  <trajectoryStation>
   <md uom="m">1</md>
 </trajectory>
</trajectorys>
