# cmake -DLIST=<file of source paths, ;-separated> -DTAG=<build type, compiler>
#       -DOUT=<source_hash.cpp> -P source_hash.cmake
# Writes OUT defining inkflow::pipeline::extraction_source_hash(): the SHA-256
# of the listed files' contents and TAG, so the stroke cache's keys change
# whenever a source the extraction is built from changes (app/pipeline/
# extraction_cache.h).
file(READ "${LIST}" files)
set(all "${TAG}")
foreach(f IN LISTS files)
  file(SHA256 "${f}" h)
  string(APPEND all ";${h}")
endforeach()
string(SHA256 digest "${all}")
string(SUBSTRING "${digest}" 0 16 digest)
file(WRITE "${OUT}.tmp"
  "// Written by cmake/source_hash.cmake at build time; do not edit.\n"
  "#include \"app/pipeline/extraction_cache.h\"\n"
  "const char* inkflow::pipeline::extraction_source_hash() { return \"${digest}\"; }\n")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.tmp")
