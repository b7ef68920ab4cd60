# Three layers (STYLE.md): core (Eigen only), io (yaml-cpp, HDF5), sim (scenes that
# combine them), plus thin executables in apps/.  Sources are globbed per folder so that
# adding a concept file needs no CMake edit; re-run cmake after adding a file.

file(GLOB BRAID_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_library(braid_core STATIC ${BRAID_CORE_SOURCES})
target_include_directories(braid_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(braid_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
# The four-lane beam kernel (core/beam_kernel_avx.cpp), predictor and corrector loops
# (core/predictor_avx.cpp, core/corrector_avx.cpp), triads (core/rotation_avx.cpp) and
# centerline projection trials (core/centerline_avx.cpp):
# -mavx on those files only, without FMA so that they compute
# bitwise what the baseline build does; used only where the CPU has AVX (checked at run
# time).  Left out for other compilers and processors.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/core/beam_kernel_avx.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/core/corrector_avx.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/core/predictor_avx.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/core/rotation_avx.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/core/centerline_avx.cpp
    PROPERTIES COMPILE_OPTIONS "-mavx;-mno-fma")
  target_compile_definitions(braid_core PRIVATE BRAID_AVX4_KERNEL)
endif()

configure_file(${CMAKE_CURRENT_SOURCE_DIR}/io/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/io/version.h @ONLY)
file(GLOB BRAID_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(braid_io STATIC ${BRAID_IO_SOURCES})
target_include_directories(braid_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated ${HDF5_INCLUDE_DIRS})
target_compile_definitions(braid_io PUBLIC ${HDF5_DEFINITIONS})
target_link_libraries(braid_io PUBLIC braid_core yaml-cpp ${HDF5_LIBRARIES} ${HDF5_HL_LIBRARIES})

file(GLOB BRAID_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
add_library(braid_sim STATIC ${BRAID_SIM_SOURCES})
target_link_libraries(braid_sim PUBLIC braid_io)

foreach(app braid-geometry braid-sdf braid-sim braid-post)
  add_executable(${app} ${CMAKE_CURRENT_SOURCE_DIR}/apps/${app}.cpp)
  target_link_libraries(${app} PRIVATE braid_sim)
  set_target_properties(${app} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()
