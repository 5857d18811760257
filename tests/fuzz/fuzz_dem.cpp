// The DEM loader with its sidecar (ground/terrain/terrain_io): input = u16 sidecar length, the
// sidecar JSON, then the TIFF bytes. A file is loaded or refused as TerrainIoError naming it.
#include <cmath>
#include <cstdint>
#include <string>

#include "fuzz_util.hpp"
#include "ground/terrain/terrain_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::size_t side = std::min<std::size_t>(size - 2, std::size_t{data[0]} << 8 | data[1]);
  const std::string json = rp::fuzz::scratch_dir() + "/dem.json";
  std::filesystem::remove(json);
  if (side > 0) rp::fuzz::write_input("dem.json", data + 2, side);
  const std::string tiff = rp::fuzz::write_input("dem.tif", data + 2 + side, size - 2 - side);
  rp::ground::DemOptions o;
  if (side == 0) o.res_m = 0.1;  // no sidecar: still reach the image checks
  try {
    const rp::ground::HeightGrid g = rp::ground::load_dem(tiff, o);
    if (g.nx() < 2 || g.ny() < 2 || !(g.res_m() > 0)) __builtin_trap();
    for (int i = 0; i < g.nx() * g.ny(); ++i)
      if (!std::isfinite(g.data()[i])) __builtin_trap();  // the loader refuses NaN and inf
  } catch (const rp::ground::TerrainIoError& e) {
    if (std::string(e.what()).find("dem.") == std::string::npos) __builtin_trap();
  }
  return 0;
}
