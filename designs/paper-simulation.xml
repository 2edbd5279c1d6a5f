<?xml version="1.0" encoding="UTF-8"?>
<design xmlns="urn:plenum:design:1" name="paper-simulation" date="2026-12-14">
  <sheet width="600mm" height="600mm" thickness="3.175mm" material="polycarbonate"/>
  <array shape="disc" radius="250mm" min-spacing="50mm" drills="#40-#25"/>
  <pendulum length="445mm" mass="9g" rod-mass="0g" cone-radius="19mm" cone-half-angle="30deg"/>
  <air supply="pressure" plenum-pressure="102500Pa" ambient-pressure="101000Pa" density="1.225kg/m3" gravity="9.8m/s2"/>
  <holes>
    <hole id="1" x="59.26684354930443mm" y="-117.53330136047295mm" drill="#28"/>
    <hole id="2" x="-178.79834638288048mm" y="47.57811339893446mm" drill="#36"/>
    <hole id="3" x="160.02877397555412mm" y="50.84642926923953mm" drill="#27"/>
    <hole id="4" x="127.25476645666814mm" y="209.63430650472404mm" drill="#27"/>
    <hole id="5" x="72.91111656886345mm" y="181.89309836899795mm" drill="#25"/>
    <hole id="6" x="209.67999434062588mm" y="-50.71626854501174mm" drill="#35"/>
    <hole id="7" x="15.527122162834026mm" y="123.48333283805341mm" drill="#37"/>
    <hole id="8" x="-195.38962004459015mm" y="-65.37149502335318mm" drill="#29"/>
    <hole id="9" x="98.09314923167976mm" y="-172.5703332196623mm" drill="#27"/>
    <hole id="10" x="-157.79777802715043mm" y="123.01206729535896mm" drill="#40"/>
    <hole id="11" x="-0.9886262277583656mm" y="217.82402317863895mm" drill="#27"/>
    <hole id="12" x="-0.10226204559251754m" y="-126.86486658712903mm" drill="#40"/>
    <hole id="13" x="-35.10873461645489mm" y="15.851441136689806mm" drill="#30"/>
    <hole id="14" x="-51.60340346940461mm" y="139.9718656411922mm" drill="#28"/>
    <hole id="15" x="-79.07383838562085mm" y="62.33859338528127mm" drill="#40"/>
    <hole id="16" x="178.79612080166586mm" y="172.14093734573552mm" drill="#37"/>
    <hole id="17" x="114.5450647435407mm" y="89.70875632465288mm" drill="#29"/>
    <hole id="18" x="133.41074476741497mm" y="1.845414304968665mm" drill="#31"/>
    <hole id="19" x="-68.70086601417674mm" y="207.32219582782704mm" drill="#25"/>
    <hole id="20" x="-39.88925581108191mm" y="-124.17089203610139mm" drill="#25"/>
  </holes>
</design>
