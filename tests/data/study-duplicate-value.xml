<?xml version="1.0" encoding="UTF-8"?>
<!-- Pins: the same value twice on one axis (one inch as 1in and 25.4mm) is refused: two cells would share a name. -->
<study xmlns="urn:plenum:study:1">
  <base design="../../designs/default.xml"/>
  <axes><min-spacing values="1in 25.4mm"/></axes>
</study>
