#pragma once
// settle bench render: time per headless snapshot (OSMesa, llvmpipe).
#include <CLI/CLI.hpp>

namespace settle::app {

/// Registers `render` under the `bench` command.
void addBenchRenderCommand(CLI::App& bench);

}  // namespace settle::app
