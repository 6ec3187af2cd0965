# tinygltf (Debian: libtinygltf-dev, which ships the compiled library and a CMake package).
# Linked PRIVATE to morphkit_formats; only formats/gltf_morph.cpp includes its header.
if(TARGET TinyGLTF::TinyGLTF)
  return()
endif()
find_package(TinyGLTF REQUIRED)
