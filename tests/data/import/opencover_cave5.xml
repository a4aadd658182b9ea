<?xml version="1.0"?>
<!-- A five-sided 2.5 m CAVE laid out like the HLRS example in COVISE's config/examples
     (config.cave.xml): one LOCAL section per render host, two Screen entries per host for the
     two eyes of passive stereo (same geometry, imported once), the origin at the CAVE's centre,
     millimetres, z up, viewer looking along +y. -->
<COCONFIG version="1" >
 <GLOBAL>
  <COVER>
   <Stereo enable="ON" value="ON" separation="65" />
   <ViewerPosition x="0" y="-500" z="300" />
   <Near value="100" />
  </COVER>
 </GLOBAL>

 <LOCAL host="front1,front2" >
  <COVER>
   <ScreenConfig>
    <Screen width="2500" comment="FRONT" h="0.0" originX="0" originY="1250" originZ="0" height="2500" p="0.0" r="0.0" name="0" screen="0" />
    <Screen width="2500" comment="FRONT" h="0.0" originX="0" originY="1250" originZ="0" height="2500" p="0.0" r="0.0" name="1" screen="1" />
   </ScreenConfig>
   <WindowConfig>
    <Window arch="x11" width="1920" comment="MAIN" window="0" pipeIndex="0" height="1200" left="0" top="0" name="0" decoration="false" />
   </WindowConfig>
  </COVER>
 </LOCAL>

 <LOCAL host="left1,left2" >
  <COVER>
   <ScreenConfig>
    <Screen width="2500" comment="LEFT" h="90.0" originX="-1250" originY="0" originZ="0" height="2500" p="0.0" r="0.0" name="0" screen="0" />
   </ScreenConfig>
  </COVER>
 </LOCAL>

 <LOCAL host="right1,right2" >
  <COVER>
   <ScreenConfig>
    <Screen width="2500" comment="RIGHT" h="-90.0" originX="1250" originY="0" originZ="0" height="2500" p="0.0" r="0.0" name="0" screen="0" />
   </ScreenConfig>
  </COVER>
 </LOCAL>

 <LOCAL host="floor1,floor2" >
  <COVER>
   <ScreenConfig>
    <Screen width="2500" comment="BOTTOM" h="0.0" originX="0" originY="0" originZ="-1250" height="2500" p="-90.0" r="0.0" name="0" screen="0" />
   </ScreenConfig>
  </COVER>
 </LOCAL>

 <LOCAL host="ceiling1,ceiling2" >
  <COVER>
   <ScreenConfig>
    <Screen width="2500" comment="CEILING" h="0.0" originX="0" originY="0" originZ="1250" height="2500" p="90.0" r="0.0" name="0" screen="0" />
   </ScreenConfig>
  </COVER>
 </LOCAL>
</COCONFIG>
