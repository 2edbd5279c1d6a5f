<?xml version="1.0" encoding="UTF-8"?>
<!-- Pins: a heat map over an axis the study does not vary is refused. -->
<study xmlns="urn:plenum:study:1">
  <base design="../../designs/default.xml"/>
  <axes><holes values="8 16"/></axes>
  <heat-map x="holes" y="drills"/>
</study>
