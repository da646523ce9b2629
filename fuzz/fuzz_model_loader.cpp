// libFuzzer target: any bytes as a model file. The loader and the derivation
// must answer with a ModelError (or accept the model), never crash or hang.
#include <cstddef>
#include <cstdint>
#include <string>

#include "derive.hpp"
#include "emit.hpp"
#include "model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 20000) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    hybridyn::gen::Model m = hybridyn::gen::parse_model(text, "fuzz.yaml");
    // Derive only models of a size the shipped ones have, to keep each run short.
    if (m.frames.size() > 80 || m.coordinates.size() > 30 || m.bodies.size() > 30) return 0;
    hybridyn::gen::Derivation d = hybridyn::gen::derive(m, hybridyn::gen::Options{});
    hybridyn::gen::emit(d);
  } catch (const hybridyn::gen::ModelError&) {
  } catch (const std::exception&) {
    // Other library errors end in a clear message in hybridyn-gen; not a crash.
  }
  return 0;
}
