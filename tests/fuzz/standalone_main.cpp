// Runs a libFuzzer harness without libFuzzer: each argument is an input file (or a
// directory of them), passed once to LLVMFuzzerTestOneInput. Used to replay the seed
// corpus and crash reproducers with any compiler (scripts/stages/fuzz.sh).
#include <dirent.h>
#include <sys/stat.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

static int run_file(const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) { std::fprintf(stderr, "cannot open %s\n", path.c_str()); return 1; }
  std::vector<std::uint8_t> buf;
  int c;
  while ((c = std::fgetc(f)) != EOF) buf.push_back(static_cast<std::uint8_t>(c));
  std::fclose(f);
  LLVMFuzzerTestOneInput(buf.data(), buf.size());
  return 0;
}

int main(int argc, char** argv) {
  int n = 0, bad = 0;
  for (int i = 1; i < argc; ++i) {
    struct stat st;
    if (stat(argv[i], &st) != 0) { ++bad; continue; }
    if (S_ISDIR(st.st_mode)) {
      DIR* d = opendir(argv[i]);
      while (dirent* e = d ? readdir(d) : nullptr) {
        if (e->d_name[0] == '.') continue;
        bad += run_file(std::string(argv[i]) + "/" + e->d_name);
        ++n;
      }
      if (d) closedir(d);
    } else {
      bad += run_file(argv[i]);
      ++n;
    }
  }
  std::printf("replayed %d inputs\n", n);
  return bad ? 1 : 0;
}
