<?xml version="1.0"?>
<!-- One 2 x 1 m screen 2 m ahead, rolled 90 degrees (portrait), and one turned 30 degrees to the
     left (h = 30) and tilted 20 degrees back (p = 20), to check COVER's rotation order. -->
<COCONFIG version="1">
 <GLOBAL>
  <COVER>
   <ViewerPosition x="0" y="0" z="0" />
   <ScreenConfig>
    <Screen comment="portrait" name="0" width="2000" height="1000" originX="0" originY="2000" originZ="0" h="0" p="0" r="90" />
    <Screen comment="turned" name="1" width="2000" height="1000" originX="-1000" originY="1732.0508075688772" originZ="0" h="30" p="20" r="0" />
   </ScreenConfig>
  </COVER>
 </GLOBAL>
</COCONFIG>
