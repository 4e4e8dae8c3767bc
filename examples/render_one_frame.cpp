/// The smallest kinsim program: a scene in, one organized frame out.
///   render_one_frame [SCENE.yaml] OUT.pcd

#include <cmath>
#include <cstdio>
#include <exception>

#include <render/io/pcd_io.hpp>
#include <render/scene/default_scene.hpp>
#include <render/sequence/sequence_renderer.hpp>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s [SCENE.yaml] OUT.pcd\n", argv[0]);
    return 2;
  }
  try {
    // 1. Describe the world: a YAML scene file, or the built-in default (ball before a wall).
    const kinsim::SceneSpec spec =
        argc > 2 ? kinsim::load_scene(argv[1])
                 : kinsim::parse_scene(kinsim::default_scene_yaml(), "default", ".");

    // 2. Build the renderer: meshes are loaded and the Embree scene is committed once.
    kinsim::SequenceRenderer renderer(spec);

    // 3. Render frame 0: depth, points, normals, labels and colours, one entry per pixel.
    const kinsim::Frame frame = renderer.render(0);

    // 4. Use it: count the pixels with a return, and save the organized cloud as PCL would.
    std::size_t valid = 0;
    for (float z : frame.depth) valid += std::isfinite(z);
    kinsim::write_frame_pcd(argv[argc - 1], frame);
    std::printf("%dx%d frame, %zu pixels with depth, written to %s\n", frame.width(),
                frame.height(), valid, argv[argc - 1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_one_frame: %s\n", e.what());
    return 1;
  }
  return 0;
}
