<?xml version="1.0" encoding="UTF-8"?>
<!-- Pins: evaluation options the objective refuses (3 s releases) fail when the spec is read, before any folder is made. -->
<study xmlns="urn:plenum:study:1">
  <base design="../../designs/default.xml"/>
  <evaluation duration="3s"/>
</study>
