// `hexpen snapshot MODEL --out PNG [--regions] [--mesh FILE] [--size WxH] [--view iso|top|front]`:
// the model rendered offscreen (a hidden GLFW window; works under Xvfb with Mesa's llvmpipe).
// With --regions each volume's surfaces show its sweep verdict (source blue, target red,
// linking green, a volume that cannot be swept grey) and an arrow its sweep direction. With
// --mesh the mesh is drawn instead, each hex's boundary faces in its scaled-Jacobian colour (red
// 0, yellow 0.5, green 1) under the model's curves, with the quality histogram lower left.
#include <iostream>
#include <tuple>

#include "app/cli.hpp"
#include "core/cad_io.hpp"
#include "core/hex_quality.hpp"
#include "core/mesh_import.hpp"
#include "pen/camera.hpp"
#include "render/image.hpp"
#include "render/snapshot.hpp"

namespace hexpen::app {
namespace {

struct SnapshotCommandOptions {
  std::string model, out, size = "800x600", view = "iso", mesh;
  bool regions = false;
};

void take_snapshot(const SnapshotCommandOptions& opt) {
  render::SnapshotOptions options;
  std::tie(options.width, options.height) = window_size(opt.size);
  const pen::ViewAngles angles = pen::view_angles(opt.view);
  options.yaw_deg = angles.yaw_deg, options.pitch_deg = angles.pitch_deg;
  if (!opt.mesh.empty()) {
    const core::HexMesh mesh = core::read_hex_mesh(opt.mesh);
    std::vector<double> sj(mesh.hexes.size());
    for (std::size_t h = 0; h < sj.size(); ++h) sj[h] = core::hex_scaled_jacobian(mesh, int(h));
    render::write_png(render::mesh_snapshot(mesh, sj, core::import_cad(opt.model), options), opt.out);
    const auto q = core::summarise_quality(sj);
    std::cout << "wrote " << opt.out << " (" << options.width << "x" << options.height << "): " << mesh.hexes.size()
              << " hexes, scaled Jacobian min " << q.min << " mean " << q.mean << "\n";
    return;
  }
  const core::Model model = core::import_cad(opt.model);
  render::write_png(opt.regions ? render::snapshot(render::region_scene(model), {}, options)
                                : render::snapshot(model, options),
                    opt.out);
  std::cout << "wrote " << opt.out << " (" << options.width << "x" << options.height << ")\n";
}

}  // namespace

void add_snapshot_command(CLI::App& app) {
  auto opt = std::make_shared<SnapshotCommandOptions>();
  CLI::App* cmd = app.add_subcommand("snapshot", "Render the model offscreen to a PNG");
  cmd->add_option("model", opt->model, "CAD file (STEP, IGES, BREP); with --mesh, the model meshed")->required();
  cmd->add_option("--out", opt->out, "PNG to write")->required();
  cmd->add_option("--size", opt->size, "Image size WxH")->capture_default_str();
  cmd->add_option("--view", opt->view, "View")->check(CLI::IsMember({"iso", "top", "front"}))->capture_default_str();
  cmd->add_flag("--regions", opt->regions, "Colour the surfaces by each volume's sweep verdict");
  cmd->add_option("--mesh", opt->mesh, "Draw this mesh (.msh) coloured by element quality");
  cmd->callback([opt] { take_snapshot(*opt); });
}

}  // namespace hexpen::app
