<?xml version="1.0" encoding="UTF-8"?>
<design xmlns="urn:plenum:design:1" name="default" date="2026-12-14">
  <sheet width="9in" height="9in" thickness="3.175mm" material="polycarbonate"/>
  <array shape="rectangle" width="4in" height="4in" min-spacing="0.4in" drills="#40-#25"/>
  <pendulum length="445mm" mass="9g" rod-mass="6g" cone-radius="19mm" cone-half-angle="30deg"/>
  <air supply="flow" flow="3cfm" discharge="0.7196" ambient-pressure="101000Pa" density="1.225kg/m3" gravity="9.8m/s2"/>
  <holes>
    <hole id="1" x="-21.44667085423202mm" y="31.794760662755674mm" drill="#28"/>
    <hole id="2" x="5.310201972987833mm" y="-4.093442026832703mm" drill="#36"/>
    <hole id="3" x="-4.134522474483545mm" y="-44.17562121070658mm" drill="#27"/>
    <hole id="4" x="46.66750810684162mm" y="-32.990019496208205mm" drill="#27"/>
    <hole id="5" x="12.113647168247242mm" y="-30.384903408276653mm" drill="#25"/>
    <hole id="6" x="-26.26150189352626mm" y="-46.23524283869125mm" drill="#34"/>
    <hole id="7" x="24.997663581145535mm" y="45.67108421856724mm" drill="#35"/>
    <hole id="8" x="-24.693372064773218mm" y="-26.709671770974456mm" drill="#37"/>
    <hole id="9" x="18.51926706351838mm" y="5.043236920638129mm" drill="#29"/>
    <hole id="10" x="41.05395790084753mm" y="6.7734072666264735mm" drill="#32"/>
    <hole id="11" x="13.68945187479191mm" y="32.542708249088484mm" drill="#27"/>
    <hole id="12" x="14.563254595236241mm" y="-10.444731064563939mm" drill="#40"/>
    <hole id="13" x="32.73122883618517mm" y="30.479833822763343mm" drill="#27"/>
    <hole id="14" x="26.483878774110433mm" y="-24.414851987444834mm" drill="#27"/>
    <hole id="15" x="-7.027220662778918mm" y="14.076137561215692mm" drill="#40"/>
    <hole id="16" x="-46.80254618698236mm" y="-6.6374051872775235mm" drill="#30"/>
    <hole id="17" x="-13.60493372406726mm" y="-18.996993118193483mm" drill="#28"/>
    <hole id="18" x="-48.593338410901104mm" y="11.788443193702825mm" drill="#36"/>
    <hole id="19" x="-33.31632415784465mm" y="-10.530744629447293mm" drill="#40"/>
    <hole id="20" x="-15.367580992639738mm" y="-38.694683549204136mm" drill="#29"/>
  </holes>
</design>
