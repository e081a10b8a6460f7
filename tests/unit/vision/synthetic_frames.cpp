#include "synthetic_frames.hpp"

namespace dp::vision::test {

const RenderedScenario &insertion_frames() {
  static const RenderedScenario rendered = [] {
    render::ScenarioOptions o;
    o.frames = 12;
    o.supersampling = 3;
    RenderedScenario r{render::insertion_scenario(o), {}};
    std::vector<render::Renderer> renderers;
    for (const Camera &c : r.scenario.cameras) renderers.emplace_back(c);
    for (size_t f = 0; f < r.scenario.times.size(); ++f) {
      r.images.emplace_back();
      for (size_t c = 0; c < renderers.size(); ++c)
        r.images.back().push_back(
            renderers[c].render(r.scenario.planes(f), r.scenario.render_options(f, c)));
    }
    return r;
  }();
  return rendered;
}

std::array<Eigen::Vector2d, 4> truth_corners(const render::Scenario &s, size_t frame, size_t camera,
                                             size_t object, size_t marker) {
  const Isometry &world_T_object = object == 0 ? s.world_T_L[frame] : s.world_T_G[frame];
  const Marker &m = s.layout.objects[object].markers[marker];
  return render::project_marker(s.cameras[camera], world_T_object * m.object_T_marker, m.side);
}

}  // namespace dp::vision::test
