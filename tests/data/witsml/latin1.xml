<?xml version="1.0" encoding="ISO-8859-1"?>
<trajectorys version="1.4.1.1">
 <trajectory uid="t1">
  <name>Brønn 7</name>
  <trajectoryStation uid="s1">
   <md uom="m">0</md><incl uom="dega">0</incl><azi uom="dega">0</azi>
  </trajectoryStation>
  <trajectoryStation uid="s2">
   <md uom="m">100</md><incl uom="dega">2</incl><azi uom="dega">30</azi>
  </trajectoryStation>
 </trajectory>
</trajectorys>
