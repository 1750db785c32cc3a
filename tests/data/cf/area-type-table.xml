<?xml version="1.0"?>
<!-- Minimal local stand-in for the CF area-type table, so that cfchecker runs offline
     (tests/test_cf.py). vsoil writes no area_type variable, so no entry is needed
     for its checks; the real table is at cfconventions.org. -->
<area_type_table>
  <version_number>vsoil-local-1</version_number>
  <date>2026-01-01</date>
</area_type_table>
