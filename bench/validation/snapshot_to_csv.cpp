// sph_snapshot_csv: one particle snapshot (sph/io/snapshot_writer.hpp, "sph-snapshot") or
// checkpoint (sph/io/checkpoint.hpp, "sph-checkpoint": the 10-minute save of a case in
// progress, which holds the same particle fields) as a CSV table, so a post-processing script
// needs numpy and not an HDF5 binding. Positions and velocities are written with 17
// significant digits (exact round trip of the doubles).
//
//   sph_snapshot_csv SNAPSHOT.h5 [-o OUT.csv]        (stdout without -o)
//
// Columns: x, y, z [m], vx, vy, vz [m/s], kind (0 fluid, 1 wall), block (the geometry block
// the particle came from: with impact cases 0 is the drop and 1 the film). The first lines,
// starting with '#', give the snapshot's time [s], step, dimension (a snapshot's; a checkpoint
// does not store it) and particle count.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "sph/io/hdf5_file.hpp"

namespace {

int usage(int rc) {
  std::fprintf(rc == 0 ? stdout : stderr, "usage: sph_snapshot_csv SNAPSHOT.h5 [-o OUT.csv]\n");
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  std::string in, out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") return usage(0);
    if (a == "-o" && i + 1 < argc) {
      out = argv[++i];
    } else if (in.empty() && a[0] != '-') {
      in = a;
    } else {
      std::fprintf(stderr, "sph_snapshot_csv: unexpected argument '%s'\n", a.c_str());
      return usage(2);
    }
  }
  if (in.empty()) return usage(2);
  try {
    const auto h5 = sph::io::hdf5::File::openReadOnly(in);
    const std::string format = h5.hasAttribute("format") ? h5.stringAttribute("format") : "";
    if (format != "sph-snapshot" && format != "sph-checkpoint") {
      std::fprintf(stderr,
                   "sph_snapshot_csv: %s is neither a particle snapshot nor a checkpoint (attribute format = \"%s\", "
                   "allowed: \"sph-snapshot\", \"sph-checkpoint\")\n",
                   in.c_str(), format.c_str());
      return 1;
    }
    const auto x = h5.readVec3s("position");
    const auto v = h5.readVec3s("velocity");
    const auto kind = h5.readUint8s("kind");
    const auto block = h5.readInt64s("block");
    if (v.size() != x.size() || kind.size() != x.size() || block.size() != x.size()) {
      std::fprintf(stderr, "sph_snapshot_csv: %s: the particle arrays differ in length\n", in.c_str());
      return 1;
    }
    std::FILE* f = out.empty() ? stdout : std::fopen(out.c_str(), "w");
    if (f == nullptr) {
      std::fprintf(stderr, "sph_snapshot_csv: cannot write %s\n", out.c_str());
      return 1;
    }
    std::fprintf(f, "# %s %s\n# time_s %.17g\n# step %lld\n", format == "sph-snapshot" ? "snapshot" : "checkpoint",
                 in.c_str(), h5.realAttribute("time"), static_cast<long long>(h5.intAttribute("step")));
    if (h5.hasAttribute("dimension")) {
      std::fprintf(f, "# dimension %lld\n", static_cast<long long>(h5.intAttribute("dimension")));
    }
    std::fprintf(f, "# particles %zu\n", x.size());
    std::fprintf(f, "x,y,z,vx,vy,vz,kind,block\n");
    for (std::size_t i = 0; i < x.size(); ++i) {
      std::fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%lld\n", x[i].x(), x[i].y(), x[i].z(), v[i].x(), v[i].y(),
                   v[i].z(), static_cast<int>(kind[i]), static_cast<long long>(block[i]));
    }
    if (f != stdout && std::fclose(f) != 0) {
      std::fprintf(stderr, "sph_snapshot_csv: cannot finish %s\n", out.c_str());
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sph_snapshot_csv: %s\n", e.what());
    return 1;
  }
  return 0;
}
