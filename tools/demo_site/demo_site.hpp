#pragma once
// The demo site of seed 001 (Ge Shu's thesis, §5.4): 13 condominium towers, round towers, a pond,
// a swimming pool, tennis courts, a playground and a garden with many trees, as a glTF with its
// buffer beside it: importance values on the buildings, four camera viewpoints and a
// KHR_lights_punctual sun. Deterministic: the same bytes on every run, compiler and machine.

#include <cstdint>
#include <string>
#include <vector>

namespace sks::demo_site {

struct DemoSiteFiles {
  std::string gltf;               // JSON text; its buffer's uri is `bin_name`
  std::vector<std::uint8_t> bin;
};

DemoSiteFiles make_demo_site(const std::string& bin_name);

}  // namespace sks::demo_site
