# Writes OUT, a C++ source defining diffloc::FUNCTION() with the text of every DIR/*.yaml
# (name = file stem), so that built-in scenarios and presets need no files at run time.
file(GLOB files "${DIR}/*.yaml")
list(SORT files)
set(body "")
foreach(f IN LISTS files)
  get_filename_component(name "${f}" NAME_WE)
  file(READ "${f}" text)
  string(APPEND body "      {\"${name}\", R\"diffloc_yaml(${text})diffloc_yaml\"},\n")
endforeach()
file(WRITE "${OUT}.tmp" "// Generated from ${DIR}/*.yaml by cmake/embed_yaml.cmake.\n#include <string>\n#include <utility>\n#include <vector>\n\nnamespace diffloc {\nconst std::vector<std::pair<std::string, std::string>>& ${FUNCTION}() {\n  static const std::vector<std::pair<std::string, std::string>> kFiles = {\n${body}  };\n  return kFiles;\n}\n}  // namespace diffloc\n")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.tmp")
