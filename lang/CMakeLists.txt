volt_library(lang
  SOURCES Source.cpp Parser.cpp Value.cpp Evaluator.cpp MathFunctions.cpp
  DEPENDS volt::util OpenVDB::openvdb)
