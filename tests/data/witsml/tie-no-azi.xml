<?xml version="1.0" encoding="UTF-8"?>
<trajectorys version="1.4.1.1">
 <trajectory uid="t1">
  <trajectoryStation uid="s1">
   <md uom="m">0</md><incl uom="dega">0</incl><tvd uom="m">0</tvd>
  </trajectoryStation>
  <trajectoryStation uid="s2">
   <md uom="m">100</md><incl uom="dega">5</incl><azi uom="dega">45</azi>
  </trajectoryStation>
  <trajectoryStation uid="s3">
   <md uom="m">200</md><incl uom="dega">10</incl><azi uom="dega">45</azi>
  </trajectoryStation>
 </trajectory>
</trajectorys>
