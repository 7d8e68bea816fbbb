# Tests of the paper's hand-written SMART-3 regressor (runtime/paper) and its errata.

# Against an independent first-principles model (dynamics_reference.hpp): needs nothing generated.
add_executable(test_paper test_paper.cpp)
target_link_libraries(test_paper PRIVATE dynreg_paper dynreg_catch_main)
catch_discover_tests(test_paper)

# Against the generator's output, once generated/smart3/ exists.
if(TARGET dynreg_smart3)
  add_executable(test_paper_vs_generated test_paper_vs_generated.cpp)
  target_link_libraries(test_paper_vs_generated PRIVATE dynreg_paper dynreg_smart3 dynreg_catch_main)
  catch_discover_tests(test_paper_vs_generated)
endif()
