hero_add_test(test_lcmtypes_codec MODULE lcmtypes
  SOURCES test_lcmtypes_codec.cpp
  LIBS hero_lcmtypes Eigen3::Eigen)
