// Load and save of a .ctab with real content (B-Human's table from ../shared when
// present, else a table of the same kind drawn here).
#include <benchmark/benchmark.h>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "ctab/formats/c64_format.h"
#include "ctab/formats/ctab_format.h"
#include "ctab/table_io.h"

namespace {

ctab::TableDocument realTable() {
  const std::string path = std::string(CTAB_SHARED_DIR) + "/data/bhuman2009-nao/coltable.c64";
  if (auto doc = ctab::loadTable(path); doc.ok()) return std::move(doc.value());
  std::fprintf(stderr, "note: %s absent; using a drawn table\n", path.c_str());
  ctab::TableDocument doc;
  for (int i = 0; i < 40; ++i)
    doc.table.paint(ctab::Ycbcr{static_cast<std::uint8_t>(i * 6), static_cast<std::uint8_t>(90 + i),
                                static_cast<std::uint8_t>(160 - i)},
                    2, ctab::PaintOp::Add, static_cast<ctab::ClassBits>(1u << (i % 7)));
  return doc;
}

std::string scratchPath(const char* name) {
  return (std::filesystem::temp_directory_path() /
          (std::string("ctab-bench-") + std::to_string(::getpid()) + "-" + name))
      .string();
}

void BM_SaveCtab(benchmark::State& state) {
  const ctab::TableDocument doc = realTable();
  const std::string path = scratchPath("save.ctab");
  for (auto _ : state) {
    auto saved = ctab::saveTable(path, doc);
    if (!saved.ok()) state.SkipWithError(saved.error().message.c_str());
  }
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}
BENCHMARK(BM_SaveCtab)->Unit(benchmark::kMillisecond);

void BM_LoadCtab(benchmark::State& state) {
  const std::string path = scratchPath("load.ctab");
  (void)ctab::saveTable(path, realTable());
  for (auto _ : state) {
    auto doc = ctab::loadTable(path);
    if (!doc.ok()) state.SkipWithError(doc.error().message.c_str());
    benchmark::DoNotOptimize(doc);
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_LoadCtab)->Unit(benchmark::kMillisecond);

// Encoding and decoding alone, without the file system.
void BM_EncodeCtab(benchmark::State& state) {
  const ctab::TableDocument doc = realTable();
  for (auto _ : state)
    benchmark::DoNotOptimize(ctab::encodeCtab(doc));
}
BENCHMARK(BM_EncodeCtab)->Unit(benchmark::kMillisecond);

void BM_DecodeCtab(benchmark::State& state) {
  const ctab::Bytes bytes = ctab::encodeCtab(realTable());
  for (auto _ : state)
    benchmark::DoNotOptimize(ctab::decodeCtab(bytes, "bench.ctab"));
}
BENCHMARK(BM_DecodeCtab)->Unit(benchmark::kMillisecond);

// Baseline: the same table as B-Human's .c64, the format teams load today.
void BM_SaveC64(benchmark::State& state) {
  const ctab::TableDocument doc = realTable();
  const std::string path = scratchPath("save.c64");
  for (auto _ : state) {
    auto saved = ctab::saveTable(path, doc);
    if (!saved.ok()) state.SkipWithError(saved.error().message.c_str());
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_SaveC64)->Unit(benchmark::kMillisecond);

void BM_LoadC64(benchmark::State& state) {
  const std::string path = scratchPath("load.c64");
  (void)ctab::saveTable(path, realTable());
  for (auto _ : state)
    benchmark::DoNotOptimize(ctab::loadTable(path));
  std::filesystem::remove(path);
}
BENCHMARK(BM_LoadC64)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
