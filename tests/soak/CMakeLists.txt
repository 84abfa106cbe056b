# Soak tests: many generated vehicles and a long editor session, memory flat. Bounded in time
# (100 000 vehicles and 10 000 edits, about 75 s here; fewer under ASan);
# MCL_SOAK_VEHICLES and MCL_SOAK_EDITS change the counts.
file(GLOB SOAK_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mcl_add_test(soak_tests SOURCES ${SOAK_TEST_SOURCES} LIBS mcl_engine mcl_lsp)
set_tests_properties(soak_tests PROPERTIES TIMEOUT 600)
