# Soak tests: many generated vehicles and a long editor session, memory flat. Bounded in time
# (well under a minute each); MCL_SOAK_VEHICLES and MCL_SOAK_EDITS make them longer.
file(GLOB SOAK_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mcl_add_test(soak_tests SOURCES ${SOAK_TEST_SOURCES} LIBS mcl_engine mcl_lsp)
set_tests_properties(soak_tests PROPERTIES TIMEOUT 180)
