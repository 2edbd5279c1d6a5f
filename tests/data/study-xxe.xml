<?xml version="1.0" encoding="UTF-8"?>
<!-- Pins: an external entity in a study spec is refused and the file it names never shows. -->
<!DOCTYPE study [
  <!ENTITY secret SYSTEM "design-xxe-secret.txt">
]>
<study xmlns="urn:plenum:study:1" name="&secret;">
  <base design="../../designs/default.xml"/>
</study>
