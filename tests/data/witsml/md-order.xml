<?xml version="1.0" encoding="UTF-8"?>
<trajectorys version="1.4.1.1">
 <trajectory uid="t1">
  <trajectoryStation uid="s1">
   <md uom="ft">1000</md><incl uom="dega">0</incl><azi uom="dega">0</azi>
  </trajectoryStation>
  <trajectoryStation uid="s2">
   <md uom="ft">900</md><incl uom="dega">10</incl><azi uom="dega">30</azi>
  </trajectoryStation>
  <trajectoryStation uid="s3">
   <md uom="ft">1100</md><azi uom="dega">30</azi>
  </trajectoryStation>
 </trajectory>
</trajectorys>
