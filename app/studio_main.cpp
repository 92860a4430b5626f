// ctab-studio: the colour table editor. Everything is in ui/; see ui/studio_app.h.
#include "studio_app.h"

int main(int argc, char** argv) {
  return studio::runStudio(argc, argv);
}
