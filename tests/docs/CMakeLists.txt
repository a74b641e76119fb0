# The key tables in the READMEs against the field tables they are generated from.
rad_add_test(readme_tables_test
  SOURCES readme_tables_test.cc
  LIBS rad::scenarios rad::sim rad::hw)
