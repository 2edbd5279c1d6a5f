<?xml version="1.0" encoding="UTF-8"?>
<!-- Pins: a base design that does not exist is named in the message. -->
<study xmlns="urn:plenum:study:1">
  <base design="no-such-design.xml"/>
</study>
