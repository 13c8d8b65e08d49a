# triaxcal: the desktop application, a main.cpp over triaxcal_ui.
add_executable(triaxcal main.cpp)
target_link_libraries(triaxcal PRIVATE triaxcal_ui Qt6::Widgets)
target_compile_definitions(triaxcal PRIVATE TRIAXCAL_VERSION="${PROJECT_VERSION}")
triaxcal_warnings(triaxcal)
install(TARGETS triaxcal RUNTIME DESTINATION bin)
