// One entry point per fuzz target. With RAD_FUZZ_LIBFUZZER each source is its own libFuzzer
// program; otherwise the entry points are plain functions the corpus replay test calls.
#pragma once

#include <cstddef>
#include <cstdint>

#ifdef RAD_FUZZ_LIBFUZZER
#define RAD_FUZZ_TARGET(name) \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
#else
#define RAD_FUZZ_TARGET(name) int name(const std::uint8_t* data, std::size_t size)
#endif

namespace rad::fuzz {

// Each returns 0; a crash, a sanitizer report or an exception other than ConfigError is a bug.
int FuzzScenario(const std::uint8_t* data, std::size_t size);
int FuzzControllerConfig(const std::uint8_t* data, std::size_t size);
int FuzzNluData(const std::uint8_t* data, std::size_t size);
int FuzzNluParse(const std::uint8_t* data, std::size_t size);
int FuzzSimConfig(const std::uint8_t* data, std::size_t size);
int FuzzRasaApi(const std::uint8_t* data, std::size_t size);
int FuzzRobotProtocol(const std::uint8_t* data, std::size_t size);
int FuzzPersonLink(const std::uint8_t* data, std::size_t size);
int FuzzAudio(const std::uint8_t* data, std::size_t size);  // builds with rad::speech only

}  // namespace rad::fuzz
