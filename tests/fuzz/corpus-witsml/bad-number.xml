<?xml version="1.0" encoding="UTF-8"?>
<trajectorys xmlns:w="http://www.witsml.org/schemas/1series" version="1.4.1.1">
 <w:trajectory uid="t1">
  <w:trajectoryStation uid="s1">
   <w:md uom="m">100</w:md><w:incl uom="dega">0</w:incl><w:azi uom="dega">0</w:azi>
  </w:trajectoryStation>
  <w:trajectoryStation uid="s2">
   <w:md uom="m">2OO</w:md><w:incl uom="dega">10</w:incl><w:azi uom="dega">30</w:azi>
  </w:trajectoryStation>
 </w:trajectory>
</trajectorys>
