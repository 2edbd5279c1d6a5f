<?xml version="1.0" encoding="UTF-8"?>
<!-- docs/study-holes-drills.xml: the paper's closing question for the built
     device (designs/default.xml): chaotic coverage J against the number of
     holes and the drill they are all drilled with, at the paper's 1500 Pa and
     behind the 3 cfm compressor.  `plenum study docs/study-holes-drills.xml
     -o holes-drills` made the figure and the table in the README. -->
<study xmlns="urn:plenum:study:1" name="holes-drills" seed="1">
  <base design="../designs/default.xml"/>
  <axes>
    <holes values="8 16 24 32 40"/>
    <drills values="#40 #36 #32 #28 #25"/>
    <supply values="102500Pa 3cfm"/>
  </axes>
  <cell random="10" seeds="2" evaluations="60" algorithm="esch"/>
  <evaluation releases="64" duration="30s" seed="1"/>
  <heat-map x="holes" y="drills"/>
</study>
