<?xml version="1.0" encoding="UTF-8"?>
<!-- Pins: a design file given as a study spec is refused, naming the namespace expected. -->
<study xmlns="urn:plenum:design:1">
  <base design="../../designs/default.xml"/>
</study>
