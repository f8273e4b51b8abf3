# pybind11 extension pardyn._core: every python/src/*.cpp (one bind_<family>.cpp per robot
# family plus module.cpp) is compiled into it. Built by `pip install .` (PARDYN_BUILD_PYTHON).
find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
# No link-time optimisation: the kernels are header templates inlined in each binding's own
# translation unit, so LTO buys nothing here and its link took a large part of `pip install .`.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
find_package(pybind11 CONFIG REQUIRED)

file(GLOB PARDYN_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_core ${PARDYN_PYTHON_SOURCES})
target_link_libraries(_core PRIVATE pardyn::pardyn)
target_include_directories(_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(_core PRIVATE cxx_std_17)
target_compile_options(_core PRIVATE -Wall -Wextra)

install(TARGETS _core LIBRARY DESTINATION pardyn)
