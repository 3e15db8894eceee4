# rotorforge_observer: the choice of the fault observer's learning rate Gamma and LMI decay
# rate by simulated estimation cost (Section IV, Theorem 4.1, (49) and (51)), every candidate
# solved by the LMI layer and certified; the runtime observer (runtime/fault_observer.hpp) is
# what is simulated.
add_library(rotorforge_observer STATIC fault_signals.cpp estimation_cost.cpp observer_selection.cpp selection_json.cpp)
target_include_directories(rotorforge_observer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorforge_observer PUBLIC rotorforge_lmi rotorforge_sim rotorforge_runtime)
target_compile_options(rotorforge_observer PRIVATE ${ROTORFORGE_WARNINGS})
