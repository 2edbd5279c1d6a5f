<?xml version="1.0" encoding="UTF-8"?>
<!-- Pins: a value that makes the design senseless (a spacing of 1e300 m) is refused, naming it. -->
<study xmlns="urn:plenum:study:1">
  <base design="../../designs/default.xml"/>
  <axes><min-spacing values="1e300m"/></axes>
</study>
