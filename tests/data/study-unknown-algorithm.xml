<?xml version="1.0" encoding="UTF-8"?>
<!-- Pins: an unknown algorithm is named with the list of known ones. -->
<study xmlns="urn:plenum:study:1">
  <base design="../../designs/default.xml"/>
  <cell algorithm="simplex"/>
</study>
