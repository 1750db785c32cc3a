<?xml version="1.0"?>
<!-- Minimal local stand-in for the CF standardized region list, so that cfchecker runs
     offline (tests/test_cf.py). vsoil writes no "region" variable, so no entry is needed
     for its checks; the real list is at cfconventions.org. -->
<standardized_region_list>
  <version_number>vsoil-local-1</version_number>
  <date>2026-01-01</date>
</standardized_region_list>
