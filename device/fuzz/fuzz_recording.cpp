// libFuzzer target: raw recordings (magcal record writes them, magcal replay and the workstation
// read them). The reader takes a path, so each input is written to one in-memory file first.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/fuzz/fuzz_parser.h"
#include "device/recording/recording_reader.h"

namespace {

// An anonymous in-memory file, opened by the reader through /proc: nothing to clean up at exit.
struct Scratch {
  int fd = memfd_create("magcal-fuzz-recording", 0);
  std::string path = "/proc/self/fd/" + std::to_string(fd);
};

const Scratch& scratch() {
  static const Scratch* s = new Scratch;  // never destroyed: exit handlers may still run inputs
  if (s->fd < 0) std::abort();
  return *s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace magcal;
  const Scratch& file = scratch();
  if (ftruncate(file.fd, 0) != 0 ||
      (size > 0 && pwrite(file.fd, data, size, 0) != static_cast<ssize_t>(size)))
    std::abort();
  fuzz::parseOrRefuse(data, size, [&](const std::string&) {
    device::RecordingReader reader(scratch().path);
    std::size_t bytes = 0;
    while (auto r = reader.next()) {
      fuzz::check(r->port < reader.ports().size());
      bytes += r->bytes.size();
    }
    fuzz::check(bytes <= (1u << 30));
  });
  return 0;
}
