#include "view/viewer.h"

#include "view/scene.h"
#include "view/session.h"

namespace relievo::view {

void run_viewer(const ViewOptions& options) {
  Scene scene = load_scene(options.input);
  Session session(options, std::move(scene));
  if (options.automated())
    session.run_automated();
  else
    session.run_interactive();
}

}  // namespace relievo::view
