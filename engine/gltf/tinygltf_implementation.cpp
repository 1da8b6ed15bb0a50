// The one translation unit that compiles tinygltf. No stb_image (Debian ships no stb headers;
// images stay encoded until a renderer decodes them through OpenImageIO), no external images
// (image_reader.cpp reads them), and no default file access: the loader installs callbacks
// confined to the glTF's folder (confined_files.hpp). The same
// definitions are set for every file of this library in engine/gltf/CMakeLists.txt.

// tinygltf 2.7 forgets to include <fstream> when TINYGLTF_NO_FS is set, yet its writers use it.
#include <fstream>

#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
