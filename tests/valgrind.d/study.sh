# tests/valgrind.sh sources this for each design $d (named $n): a study of
# one cell on $d (one random layout, one optimisation of three evaluations,
# two releases) on two threads, then its rerun, which keeps the cell.
cat > "$tmp/study.xml" <<SPEC
<?xml version="1.0" encoding="UTF-8"?>
<study xmlns="urn:plenum:study:1" name="vg">
  <base design="$d"/>
  <axes><holes values="5"/></axes>
  <cell random="1" seeds="1" evaluations="3"/>
  <evaluation releases="2" duration="10s"/>
</study>
SPEC
rm -rf "$tmp/study"
vgrun "study/$n" study "$tmp/study.xml" -o "$tmp/study" --threads 2 --quiet
vgrun "study-rerun/$n" study "$tmp/study.xml" -o "$tmp/study" --quiet
