<?xml version="1.0" encoding="UTF-8"?>
<!-- Pins: a length without its unit is refused. -->
<study xmlns="urn:plenum:study:1">
  <base design="../../designs/default.xml"/>
  <axes><min-spacing values="0.4in 10"/></axes>
</study>
