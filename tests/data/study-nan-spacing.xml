<?xml version="1.0" encoding="UTF-8"?>
<!-- Pins: NaN is not a spacing. -->
<study xmlns="urn:plenum:study:1">
  <base design="../../designs/default.xml"/>
  <axes><min-spacing values="nanin"/></axes>
</study>
