<?xml version="1.0"?>
<!-- The CF standard names vsoil writes, with their canonical units as in the CF
     standard-name table (version 93): the offline fallback of tests/test_cf.py when the
     compliance-checker package (which ships the whole table) is not installed.
     test_local_standard_name_subset_matches_the_cf_table keeps it equal to the real table.
     Descriptions: https://cfconventions.org/standard-names.html -->
<standard_name_table>
  <version_number>93-vsoil-subset</version_number>
  <last_modified>2026-03-17T10:53:20Z</last_modified>
  <entry id="dry_soil_density"><canonical_units>kg m-3</canonical_units></entry>
  <entry id="platform_heave_up"><canonical_units>m</canonical_units></entry>
  <entry id="platform_speed_wrt_ground"><canonical_units>m s-1</canonical_units></entry>
  <entry id="soil_density"><canonical_units>kg m-3</canonical_units></entry>
</standard_name_table>
