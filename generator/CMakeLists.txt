# The generator: GiNaC (computer algebra), yaml-cpp (model files), Eigen (the
# numeric mobility check), OpenSSL (the model hash in every generated file).
# urdfdom (with TinyXML, for the joints' order in the file, which urdfdom's
# maps lose): URDF import, left out where it is not installed.
add_library(hybridyn_genlib STATIC model.cpp expression.cpp tape.cpp derive.cpp emit.cpp kkt.cpp urdf.cpp)
target_include_directories(hybridyn_genlib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hybridyn_genlib PUBLIC PkgConfig::GINAC yaml-cpp Eigen3::Eigen OpenSSL::Crypto)
pkg_check_modules(URDFDOM IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML IMPORTED_TARGET tinyxml)
if(URDFDOM_FOUND AND TINYXML_FOUND)
  target_link_libraries(hybridyn_genlib PUBLIC PkgConfig::URDFDOM PkgConfig::TINYXML)
  target_compile_definitions(hybridyn_genlib PRIVATE HYBRIDYN_HAVE_URDF)
  set(HYBRIDYN_HAVE_URDF ON PARENT_SCOPE)
else()
  message(STATUS "hybridyn: urdfdom or TinyXML not found: hybridyn-gen without URDF import (apt-get install liburdfdom-dev)")
  set(HYBRIDYN_HAVE_URDF OFF PARENT_SCOPE)
endif()

add_executable(hybridyn-gen main.cpp)
target_link_libraries(hybridyn-gen PRIVATE hybridyn_genlib CLI11::CLI11)
set_target_properties(hybridyn-gen PROPERTIES EXPORT_NAME gen)
