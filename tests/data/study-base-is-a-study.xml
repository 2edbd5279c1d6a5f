<?xml version="1.0" encoding="UTF-8"?>
<!-- Pins: a base that is itself a study spec (a loop) is refused as not a design. -->
<study xmlns="urn:plenum:study:1">
  <base design="study-base-is-a-study.xml"/>
</study>
