// ctab-studio's command line (a contract):
//   ctab-studio [--table T] [PATHS...]
//   ctab-studio --screenshot OUT.png [--table T] [--view original|raw|resolved|blobs|split]
//               [--raw FORMAT --size WxH] [--window WxH] [PATHS...]
#pragma once

namespace studio {

/// Runs the editor (or renders one screenshot) and returns the exit code.
int runStudio(int argc, char** argv);

}  // namespace studio
