// cli: `orangesim render SCENARIO.yaml --out DIR [--camera head|top] [--noise SEED]` — builds a
// scenario's world, lets it settle and writes what a camera sees: depth.tiff, depth.png, rgb.png,
// seg.png and camera.json (and depth_stereo.tiff with --noise).
#include <cstdint>
#include <memory>
#include <optional>

#include "cli/commands.h"
#include "cli/options.h"
#include "core/log.h"
#include "experiment/render_scene.h"

namespace orangesim::cli {

void addRenderCommand(CLI::App& app) {
  struct Args {
    std::string scenario, out, camera = "head";
    int preview = 0;
    std::int64_t noise_seed = -1;
    bool links = false, overwrite = false;
    std::string root = defaultProjectRoot();
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "render", "Render a scenario's settled world: metric depth, RGB, segmentation, camera");
  sub->add_option("scenario", args->scenario, "robot_view scenario YAML (experiments/render/)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--out", args->out,
                  "folder for depth.tiff, depth.png, rgb.png, seg.png, "
                  "camera.json")
      ->required();
  sub->add_option("--camera", args->camera,
                  "head (the robot's), top (1 m above the object) or free (the scenario's "
                  "camera.position and camera.look_at)")
      ->check(CLI::IsMember({"head", "top", "free"}))
      ->capture_default_str();
  sub->add_option("--preview", args->preview,
                  "also write preview.png: RGB and depth side by side, this many pixels wide each")
      ->check(CLI::Range(16, 4096));
  sub->add_option("--noise", args->noise_seed,
                  "also write depth_stereo.tiff: the structured-light sensor model's depth "
                  "(Jacquard's stereo image), seeded with this number")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--segment-links", args->links, "one segmentation id per link, not per body");
  addOverwriteFlag(*sub, args->overwrite);
  sub->add_option("--root", args->root, "project folder holding robots/ and objects/")
      ->check(CLI::ExistingDirectory)
      ->capture_default_str();
  sub->callback([args] {
    // Before the scene is built: a used folder is refused (or emptied) up front.
    prepareOut(args->out, args->overwrite);
    const experiment::SceneView view = experiment::renderScenario(
        args->scenario, args->root, experiment::parseCameraChoice(args->camera),
        args->noise_seed >= 0 ? std::optional<std::uint64_t>(std::uint64_t(args->noise_seed))
                              : std::nullopt,
        args->links ? render::Segmentation::kLink : render::Segmentation::kBody);
    experiment::writeSceneView(view, args->out, args->preview);
    log().info("render: {} camera, {}x{}, written to {}", args->camera, view.frame.width,
               view.frame.height, args->out);
  });
}

}  // namespace orangesim::cli
