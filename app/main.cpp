// easel: render, inspect and view medical volumes. A thin front end over the Easel libraries.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "app/commands.h"
#include "data/error.h"

int main(int argc, char** argv) {
  CLI::App app{"Easel: medical volume rendering beyond single voxel values"};
  app.require_subcommand(1);
  int exitCode = 0;
  easel::app::addRenderCommand(app, exitCode);
  easel::app::addInfoCommand(app, exitCode);
  easel::app::addViewCommand(app, exitCode);
  easel::app::addQualityCommand(app, exitCode);
  easel::app::addVesselnessCommand(app, exitCode);
  easel::app::addTuneVesselsCommand(app, exitCode);
  easel::app::addRegisterCommand(app, exitCode);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const easel::Error& e) {
    std::fprintf(stderr, "easel: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "easel: internal error: %s\n", e.what());
    return 2;
  }
  return exitCode;
}
