<?xml version="1.0" encoding="UTF-8"?>
<trajectorys version="1.4.1.1">
 <trajectory uid="t1">
  <trajectoryStation uid="s1">
   <md uom="m">0</md><incl uom="dega">0</incl><azi uom="dega">0</azi>
  </trajectoryStation>
  <trajectoryStation uid="s2">
   <md uom="M">100</md><incl uom="dega">0</incl><azi uom="dega">0</azi>
  </trajectoryStation>
 </trajectory>
</trajectorys>
