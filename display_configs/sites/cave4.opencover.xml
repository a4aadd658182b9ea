<?xml version="1.0"?>
<!--
  cavern's shipped cave4 as an OpenCOVER / COVISE configuration (COCONFIG).
  OpenCOVER's frame: millimetres, x right, y forward (the viewer looks along +y), z up, with the
  origin here at the CAVE's centre 1.0 m above the floor, as in cavern's cave4: cavern's point
  (x, y, z) in metres is (x, -z, y) * 1000 here.
  A Screen is its centre (originX/Y/Z), width and height, turned by heading h (about z), pitch p
  (about x) and roll r (about y): the left wall has h = 90, the right wall h = -90, the floor p = -90.
-->
<COCONFIG version="1">
  <GLOBAL>
    <COVER>
      <NumPipes value="1"/>
      <NumWindows value="4"/>
      <NumScreens value="4"/>
      <Stereo enable="ON" value="ON" separation="63"/>
      <ViewerPosition x="0" y="-300" z="650"/>
      <FloorHeight value="-1000"/>
      <Near value="50"/>
      <Far value="1000000"/>

      <ScreenConfig>
        <Screen name="0" comment="front" width="3000" height="2250" originX="0"     originY="1500" originZ="125"   h="0"   p="0"   r="0"/>
        <Screen name="1" comment="left"  width="3000" height="2250" originX="-1500" originY="0"    originZ="125"   h="90"  p="0"   r="0"/>
        <Screen name="2" comment="right" width="3000" height="2250" originX="1500"  originY="0"    originZ="125"   h="-90" p="0"   r="0"/>
        <Screen name="3" comment="floor" width="3000" height="3000" originX="0"     originY="0"    originZ="-1000" h="0"   p="-90" r="0"/>
      </ScreenConfig>

      <WindowConfig>
        <Window name="0" comment="FRONT" pipeIndex="0" left="0"    top="0" width="1024" height="768"  decoration="false" stereo="true"/>
        <Window name="1" comment="LEFT"  pipeIndex="0" left="1024" top="0" width="1024" height="768"  decoration="false" stereo="true"/>
        <Window name="2" comment="RIGHT" pipeIndex="0" left="2048" top="0" width="1024" height="768"  decoration="false" stereo="true"/>
        <Window name="3" comment="FLOOR" pipeIndex="0" left="3072" top="0" width="1024" height="1024" decoration="false" stereo="true"/>
      </WindowConfig>

      <ChannelConfig>
        <Channel name="0" comment="FRONT" windowIndex="0" stereoMode="QUAD_BUFFER"/>
        <Channel name="1" comment="LEFT"  windowIndex="1" stereoMode="QUAD_BUFFER"/>
        <Channel name="2" comment="RIGHT" windowIndex="2" stereoMode="QUAD_BUFFER"/>
        <Channel name="3" comment="FLOOR" windowIndex="3" stereoMode="QUAD_BUFFER"/>
      </ChannelConfig>
    </COVER>
  </GLOBAL>
</COCONFIG>
