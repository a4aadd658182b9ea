<?xml version="1.0"?>
<COCONFIG version="1">
 <GLOBAL>
  <COVER>
   <ScreenConfig>
    <Screen comment="FRONT" name="0"
            width="2,5m" height="2500"
            originX="0" originY="1250" originZ="0" h="0" p="0" r="0" />
   </ScreenConfig>
  </COVER>
 </GLOBAL>
</COCONFIG>
