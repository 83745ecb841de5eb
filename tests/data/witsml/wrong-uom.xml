<?xml version="1.0" encoding="UTF-8"?>
<trajectorys xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1">
 <trajectory uid="t1">
  <name>wrong uom</name>
  <trajectoryStation uid="s1">
   <md uom="m">100</md><incl uom="dega">0</incl><azi uom="dega">0</azi>
  </trajectoryStation>
  <trajectoryStation uid="s2">
   <md uom="m">200</md><incl uom="gon">10</incl><azi uom="dega">30</azi>
  </trajectoryStation>
 </trajectory>
</trajectorys>
