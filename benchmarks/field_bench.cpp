// field_bench: load time, memory and locate+interpolate throughput of a field.h5 (issue 2's
// benchmark; target 5 million hinted lookups per second per core). Not a test: prints figures.
//   field_bench FIELD.h5 [--particles N] [--steps S] [--fraction F] [--seed K]
// Particle-like paths: each particle starts at a random cell centre and moves F times the local
// cell size (cube root of the cell volume) per step along the local gas velocity (a random
// direction where U = 0), turning when a step would leave the gas. The paths are generated first;
// only the sample() calls are timed, step-major over all particles as a DEM step would do.
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <algorithm>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "field_data.h"
#include "frozen_field.h"
#include "tet_field.h"

namespace {
using namespace erodem::field;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// CPU time of the calling thread [s]: per-core rates stay meaningful on a busy machine.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// /proc/self/status entry in MiB (VmRSS: now, VmHWM: peak).
double proc_status_mib(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string k;
  while (in >> k) {
    double kb = 0;
    if (k == std::string(key) + ":" && in >> kb) return kb / 1024.0;
    std::getline(in, k);
  }
  return -1;
}

constexpr int kRepeats = 3;

struct Options {
  std::string path;
  int particles = 10000, steps = 100;
  double fraction = 0.3;
  unsigned seed = 1;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "field_bench: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--particles")
      o.particles = std::stoi(next());
    else if (a == "--steps")
      o.steps = std::stoi(next());
    else if (a == "--fraction")
      o.fraction = std::stod(next());
    else if (a == "--seed")
      o.seed = static_cast<unsigned>(std::stoul(next()));
    else if (a == "--help") {
      std::cout
          << "usage: field_bench FIELD.h5 [--particles N] [--steps S] [--fraction F] [--seed K]\n";
      std::exit(0);
    } else if (o.path.empty())
      o.path = a;
    else {
      std::cerr << "field_bench: unexpected argument '" << a << "'\n";
      std::exit(2);
    }
  }
  if (o.path.empty()) {
    std::cerr << "field_bench: missing FIELD.h5 (see --help)\n";
    std::exit(2);
  }
  return o;
}

} // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  try {
    const double rss0 = proc_status_mib("VmRSS");
    const auto t0 = Clock::now();
    const auto field = FrozenField::load(o.path);
    const double t_load = seconds_since(t0);
    const double cpu_load = thread_cpu_seconds();
    const double rss1 = proc_status_mib("VmRSS"), hwm1 = proc_status_mib("VmHWM");
    const auto& tf = dynamic_cast<const TetField&>(*field);
    std::printf("field        %s\n", field->source().c_str());
    std::printf("load         %.3f s wall, %.3f s CPU (read + validate + tet decomposition)\n",
                t_load, cpu_load);
    std::printf("memory       RSS +%.1f MiB after load (peak during load %.1f MiB total); "
                "decomposition %.1f MiB = %.0f B/cell\n",
                rss1 - rss0, hwm1, tf.memory_bytes() / 1048576.0,
                static_cast<double>(tf.memory_bytes()) / field->n_cells());

    // Paths (untimed). Cell sizes and centres come from the file's mesh.
    const FieldData data = read_field_h5(o.path);
    const FieldMesh& m = data.mesh;
    std::mt19937_64 rng(o.seed);
    std::uniform_int_distribution<std::int64_t> pick(0, m.n_cells() - 1);
    std::normal_distribution<double> gauss(0.0, 1.0);
    auto centre = [&](std::int64_t c) {
      return Vec3{m.cell_centres[3 * c], m.cell_centres[3 * c + 1], m.cell_centres[3 * c + 2]};
    };
    const std::size_t np = o.particles, ns = o.steps;
    std::vector<Vec3> pos(np * ns); // pos[s * np + p]
    std::size_t restarts = 0;
    for (std::size_t p = 0; p < np; ++p) {
      Vec3 x = centre(pick(rng));
      Hint h = kNoHint;
      GasSample g;
      field->sample(x, h, g);
      for (std::size_t s = 0; s < ns; ++s) {
        pos[s * np + p] = x;
        const double len = o.fraction * std::cbrt(m.cell_volumes[tf.cell_of(h)]);
        Vec3 dir = g.U;
        bool moved = false;
        for (int attempt = 0; attempt < 20 && !moved; ++attempt) {
          double n = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
          if (n < 1e-12 || attempt > 0) {
            dir = {gauss(rng), gauss(rng), gauss(rng)};
            n = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
          }
          const Vec3 y{x[0] + len * dir[0] / n, x[1] + len * dir[1] / n, x[2] + len * dir[2] / n};
          Hint hy = h;
          if (field->sample(y, hy, g) == Location::Inside) {
            x = y;
            h = hy;
            moved = true;
          }
        }
        if (!moved) {
          ++restarts;
          x = centre(pick(rng));
          h = kNoHint;
          field->sample(x, h, g);
        }
      }
    }
    std::printf("paths        %zu particles x %zu steps, step = %.2f x local cell size along U "
                "(%zu restarts)\n",
                np, ns, o.fraction, restarts);

    // Hinted. Three orders of the same samples: particle after particle (each particle's path in
    // one go: the cache-friendliest), step after step with the particles sorted by their start
    // cell (what LIGGGHTS does with its periodic spatial atom sort), and step after step in random
    // particle order (cache-hostile worst case).
    std::vector<std::size_t> sorted(np), shuffled(np);
    for (std::size_t p = 0; p < np; ++p)
      sorted[p] = shuffled[p] = p;
    {
      std::vector<std::int64_t> cell0(np);
      for (std::size_t p = 0; p < np; ++p) {
        Hint h = kNoHint;
        GasSample g;
        field->sample(pos[p], h, g);
        cell0[p] = tf.cell_of(h);
      }
      std::sort(sorted.begin(), sorted.end(),
                [&](std::size_t a, std::size_t b) { return cell0[a] < cell0[b]; });
      std::shuffle(shuffled.begin(), shuffled.end(), rng);
    }
    auto step_major = [&](const std::vector<std::size_t>& order, std::size_t i0, std::size_t i1) {
      std::vector<Hint> hints(np, kNoHint);
      GasSample g;
      double sum = 0;
      for (std::size_t s = 0; s < ns; ++s)
        for (std::size_t i = i0; i < i1; ++i) {
          const std::size_t p = order[i];
          field->sample(pos[s * np + p], hints[p], g);
          sum += g.U[0] + g.U[1] + g.U[2];
        }
      return sum;
    };
    // Same, with FrozenField::prefetch() a few particles ahead (what a caller can do cheaply).
    constexpr std::size_t kAhead = 8;
    auto step_major_prefetch = [&](const std::vector<std::size_t>& order, std::size_t i0,
                                   std::size_t i1) {
      std::vector<Hint> hints(np, kNoHint);
      GasSample g;
      double sum = 0;
      for (std::size_t s = 0; s < ns; ++s)
        for (std::size_t i = i0; i < i1; ++i) {
          if (i + kAhead < i1) field->prefetch(hints[order[i + kAhead]]);
          const std::size_t p = order[i];
          field->sample(pos[s * np + p], hints[p], g);
          sum += g.U[0] + g.U[1] + g.U[2];
        }
      return sum;
    };
    auto particle_major = [&](const std::vector<std::size_t>& order, std::size_t i0,
                              std::size_t i1) {
      GasSample g;
      double sum = 0;
      for (std::size_t i = i0; i < i1; ++i) {
        Hint h = kNoHint;
        for (std::size_t s = 0; s < ns; ++s) {
          field->sample(pos[s * np + order[i]], h, g);
          sum += g.U[0] + g.U[1] + g.U[2];
        }
      }
      return sum;
    };
    double sum1 = 0;
    auto report = [&](const char* label, auto&& kernel, const std::vector<std::size_t>& order) {
      const double n = static_cast<double>(np * ns);
      // Best of kRepeats: other processes on the machine perturb single runs.
      double c1 = 1e30, w1s = 1e30;
      for (int r = 0; r < kRepeats; ++r) {
        auto w1 = Clock::now();
        double c = thread_cpu_seconds();
        sum1 += kernel(order, 0, np);
        c1 = std::min(c1, thread_cpu_seconds() - c);
        w1s = std::min(w1s, seconds_since(w1));
      }
      // Two threads (the machine's two cores), each half of the particles.
      double s0 = 0, s1 = 0, ca = 0, cb = 0;
      auto w2 = Clock::now();
      std::thread a([&] {
        ca = thread_cpu_seconds();
        s0 = kernel(order, 0, np / 2);
        ca = thread_cpu_seconds() - ca;
      });
      std::thread b([&] {
        cb = thread_cpu_seconds();
        s1 = kernel(order, np / 2, np);
        cb = thread_cpu_seconds() - cb;
      });
      a.join();
      b.join();
      const double w2s = seconds_since(w2);
      sum1 += s0 + s1;
      std::printf("hinted       %-34s 1 thread: %5.2f M/CPU-s (%4.0f ns), %5.2f M/s wall;"
                  " 2 threads: %5.2f M/CPU-s per core, %5.2f M/s wall total\n",
                  label, n / c1 / 1e6, c1 / n * 1e9, n / w1s / 1e6, n / (ca + cb) / 1e6,
                  n / w2s / 1e6);
    };
    report("particle after particle", particle_major, sorted);
    report("step-major, particles cell-sorted", step_major, sorted);
    report("step-major, random particle order", step_major, shuffled);
    report("step-major, cell-sorted, prefetch", step_major_prefetch, sorted);
    report("step-major, random, prefetch", step_major_prefetch, shuffled);

    // Cold: the same positions in shuffled order, no hint (global search through the bin grid).
    std::vector<Vec3> cold(pos.begin(), pos.begin() + std::min<std::size_t>(pos.size(), 500000));
    std::shuffle(cold.begin(), cold.end(), rng);
    double sum2 = 0;
    const auto t1 = Clock::now();
    double cpu = thread_cpu_seconds();
    for (const Vec3& x : cold) {
      Hint h = kNoHint;
      GasSample g;
      field->sample(x, h, g);
      sum2 += g.U[0] + g.U[1] + g.U[2];
    }
    cpu = thread_cpu_seconds() - cpu;
    const double t_cold = seconds_since(t1);
    std::printf("cold         %zu shuffled path points, no hint: %5.2f M/CPU-s (%4.0f ns), %5.2f "
                "M/s wall\n",
                cold.size(), cold.size() / cpu / 1e6, cpu / cold.size() * 1e9,
                cold.size() / t_cold / 1e6);
    std::printf("checksums    %.6g %.6g\n", sum1, sum2);
  } catch (const std::exception& e) {
    std::cerr << "field_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
