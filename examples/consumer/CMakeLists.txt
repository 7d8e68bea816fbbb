# A downstream project using an installed dynreg:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<dynreg prefix>
#   cmake --build build-consumer && build-consumer/consumer
# It generates the dynamics of its own robot (planar2.yaml, a 2-link planar arm) at build time
# with dynreg_generate(), links them, and also links one of the robots shipped with dynreg.
cmake_minimum_required(VERSION 3.25)
project(dynreg_consumer LANGUAGES CXX)

find_package(dynreg CONFIG REQUIRED)

# Regenerated whenever planar2.yaml changes; the library target is `planar2_dynamics`.
dynreg_generate(TARGET planar2_dynamics ROBOT planar2.yaml)

add_executable(consumer main.cpp)
target_compile_features(consumer PRIVATE cxx_std_17)
target_link_libraries(consumer PRIVATE planar2_dynamics dynreg::puma560)
