# ctest bench_quick_draco_split: every Draco row of the quick run's
# results.csv carries the connectivity / geometry split (draco_peer.cpp's
# sizesOf). The split falls back to the total only when Draco's instrumented
# second encoding is not byte for byte the measured stream; this fails if
# that ever happens silently, e.g. after a Draco upgrade changes how
# draco::Encoder sets up its encoder.
#   cmake -DCSV=<quick>/results.csv -P check_draco_split.cmake
cmake_policy(SET CMP0007 NEW)
file(STRINGS "${CSV}" lines)
list(GET lines 0 header)
string(REPLACE "," ";" columns "${header}")
list(FIND columns "family" family_at)
list(FIND columns "bpv_connectivity" connectivity_at)
list(FIND columns "bpv_geometry" geometry_at)
if(family_at LESS 0 OR connectivity_at LESS 0 OR geometry_at LESS 0)
  message(FATAL_ERROR "${CSV}: missing family / bpv_connectivity / bpv_geometry columns")
endif()
set(draco_rows 0)
foreach(line IN LISTS lines)
  # Empty fields must stay list elements: mark them before splitting.
  string(REPLACE ",," ",-," line "${line}")
  string(REPLACE ",," ",-," line "${line}")
  string(REPLACE "," ";" fields "${line}")
  list(GET fields ${family_at} family)
  if(NOT family STREQUAL "draco")
    continue()
  endif()
  math(EXPR draco_rows "${draco_rows} + 1")
  list(GET fields ${connectivity_at} connectivity)
  list(GET fields ${geometry_at} geometry)
  if(connectivity STREQUAL "-" OR geometry STREQUAL "-")
    message(FATAL_ERROR "Draco row without a split: ${line}")
  endif()
endforeach()
if(draco_rows EQUAL 0)
  message(FATAL_ERROR "${CSV}: no Draco row")
endif()
message(STATUS "${draco_rows} Draco rows, all split")
