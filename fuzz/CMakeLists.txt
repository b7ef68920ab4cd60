# libFuzzer targets for the input readers (issue 10), a project of its own so that the
# main build is untouched:  make fuzz  (clang 14, -fsanitize=fuzzer,address).
#   cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14
cmake_minimum_required(VERSION 3.18)
project(braidsim_fuzz VERSION 0.1.0 LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
add_link_options(-fsanitize=address)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C HL)
find_package(yaml-cpp REQUIRED)

# Only the readers and what they use (not the whole solver): quicker to build.
set(S ${CMAKE_CURRENT_SOURCE_DIR}/../solver)
add_library(fuzz_inputs STATIC fuzz_inputs.cpp
  ${S}/io/config.cpp ${S}/io/h5.cpp ${S}/io/mesh_file.cpp ${S}/io/stent_file.cpp ${S}/io/sdf_file.cpp
  ${S}/io/artery_file.cpp ${S}/io/sim_reader.cpp
  ${S}/core/braid_geometry.cpp ${S}/core/centerline.cpp ${S}/core/sdf_grid.cpp ${S}/core/triangle_mesh.cpp)
target_include_directories(fuzz_inputs PUBLIC ${S} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(fuzz_inputs PUBLIC ${HDF5_DEFINITIONS})
target_link_libraries(fuzz_inputs PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp ${HDF5_LIBRARIES} ${HDF5_HL_LIBRARIES})
foreach(t config mesh hdf5)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE fuzz_inputs)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
