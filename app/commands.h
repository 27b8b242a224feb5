#pragma once
// The easel subcommands. Each registers its options on the CLI11 app and runs on its own;
// all real work lives in the libraries.
namespace CLI {
class App;
}

namespace easel::app {

// Registers the subcommand; the returned callback (set on the subcommand) runs it.
void addRenderCommand(CLI::App& app, int& exitCode);
void addInfoCommand(CLI::App& app, int& exitCode);
void addViewCommand(CLI::App& app, int& exitCode);
void addQualityCommand(CLI::App& app, int& exitCode);
void addVesselnessCommand(CLI::App& app, int& exitCode);
void addTuneVesselsCommand(CLI::App& app, int& exitCode);
void addRegisterCommand(CLI::App& app, int& exitCode);

}  // namespace easel::app
