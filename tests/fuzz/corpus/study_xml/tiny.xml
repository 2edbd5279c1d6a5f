<?xml version="1.0" encoding="UTF-8"?>
<study xmlns="urn:plenum:study:1" name="tiny" seed="3">
  <base design="default.xml"/>
  <axes>
    <holes values="6 10"/>
    <drills values="#40 #30"/>
  </axes>
  <cell random="4" seeds="2" evaluations="6"/>
  <evaluation releases="4" duration="10s"/>
</study>
