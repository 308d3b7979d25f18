// Run after building the subproject consumer: cw's CVODE library must not have been built, since
// nothing in this project links it (EXCLUDE_FROM_ALL).
#include <cstdio>

int main() {
  if (std::FILE* f = std::fopen(CW_REFERENCE_ARCHIVE, "rb")) {
    std::fclose(f);
    std::printf("%s was built although nothing links it\n", CW_REFERENCE_ARCHIVE);
    return 1;
  }
  std::printf("cw consumer ok: cw::reference not built (nothing links it)\n");
  return 0;
}
