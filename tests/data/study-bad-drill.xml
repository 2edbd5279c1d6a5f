<?xml version="1.0" encoding="UTF-8"?>
<!-- Pins: drill #99 does not exist. -->
<study xmlns="urn:plenum:study:1">
  <base design="../../designs/default.xml"/>
  <axes><drills values="#40-#99"/></axes>
</study>
