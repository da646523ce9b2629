# The generator: GiNaC (computer algebra), yaml-cpp (model files), Eigen (the
# numeric mobility check), OpenSSL (the model hash in every generated file).
add_library(hybridyn_genlib STATIC model.cpp expression.cpp tape.cpp derive.cpp emit.cpp)
target_include_directories(hybridyn_genlib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hybridyn_genlib PUBLIC PkgConfig::GINAC yaml-cpp Eigen3::Eigen OpenSSL::Crypto)

add_executable(hybridyn-gen main.cpp)
target_link_libraries(hybridyn-gen PRIVATE hybridyn_genlib CLI11::CLI11)
set_target_properties(hybridyn-gen PROPERTIES EXPORT_NAME gen)
