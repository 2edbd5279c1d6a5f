<?xml version="1.0" encoding="UTF-8"?>
<!-- Pins: axes whose product is more than 100 000 cells are refused before anything runs. -->
<study xmlns="urn:plenum:study:1">
  <base design="../../designs/default.xml"/>
  <axes>
    <holes values="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
    <min-spacing values="1mm 2mm 3mm 4mm 5mm 6mm 7mm 8mm 9mm 10mm"/>
    <drills values="#40 #39 #38 #37 #36 #35 #34 #33 #32 #31"/>
    <pendulum-length values="0.3m 0.4m 0.5m 0.6m 0.7m 0.8m 0.9m 1m 1.1m 1.2m"/>
    <cone-radius values="10mm 11mm 12mm 13mm 14mm 15mm 16mm 17mm 18mm 19mm"/>
  </axes>
</study>
