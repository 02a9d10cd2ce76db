include(GoogleTest)
# Every suite, named: a missing directory is a configure error, not a silently dropped suite.
foreach(part model sim analysis cli plot figures video sweep basin telescopic report robustness)
  add_subdirectory(${part})
endforeach()
