# One GoogleTest executable per test folder (mirroring solver/), every file globbed.
find_package(GTest REQUIRED)
include(GoogleTest)

foreach(layer core io sim apps)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(sources)
    add_executable(test_${layer} ${sources})
    target_link_libraries(test_${layer} PRIVATE braid_sim GTest::gtest GTest::gtest_main)
    target_compile_definitions(test_${layer} PRIVATE
      BRAID_SOURCE_DIR="${CMAKE_SOURCE_DIR}" BRAID_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
    gtest_discover_tests(test_${layer} WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
      PROPERTIES LABELS ${layer} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

# The readers' fuzz entry points, shared with fuzz/ (test_fuzz_regressions.cpp).
target_sources(test_io PRIVATE ${CMAKE_SOURCE_DIR}/fuzz/fuzz_inputs.cpp)
target_include_directories(test_io PRIVATE ${CMAKE_SOURCE_DIR}/fuzz)
