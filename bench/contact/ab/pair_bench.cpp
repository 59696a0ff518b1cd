/* ----------------------------------------------------------------------
   A/B harness for the pair loop (issue 3): the command

     pair_bench N [REF] [file PATH] [flush MB]

   times the compute() of each sub-style of the current pair_style hybrid
   (or of the one pair style) N times, the styles alternating call by call
   (order reversed every other round), each call from the same state: the
   contact history (touch flags and values of the style's fix
   NEIGH_HISTORY) is restored and forces and torques are zeroed before each
   call, outside the timed region.  It prints per style the minimum and
   median call time and the median of the per-round ratios to style REF
   (default 0) with their 10-90 % range: the machine's speed drifts by
   +-20 % over seconds on this shared machine, adjacent ~ms calls see the
   same speed.  With file PATH, every call's time is written there (a row
   per round, a column per style).  With flush MB, MB megabytes are
   written before each call (after the restore), which evicts the caches
   as the rest of a step does.  Needs a run 0 first (lists and histories).  Built as a
   plugin by pair_bench.sh; input from pb_input.py; a measurement tool,
   not part of the package.
------------------------------------------------------------------------- */

#include "atom.h"
#include "comm.h"
#include "command.h"
#include "error.h"
#include "fix.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "lammpsplugin.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "pair_hybrid.h"
#include "utils.h"
#include "version.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {
// states kept by 'pair_bench save' for 'pair_bench N ... states'
struct State {
  bigint builds;    // neighbor->ncalls when saved
  std::vector<double> x, v, omega;
  std::vector<std::vector<int>> flags;
  std::vector<std::vector<double>> values;
};
std::vector<State> saved;

class PairBench : public Command {
 public:
  PairBench(LAMMPS *lmp) : Command(lmp) {}
  struct HybridAccess : PairHybrid {
    static int count(PairHybrid *p) { return p->*(&HybridAccess::nstyles); }
    static Pair *style(PairHybrid *p, int m) { return (p->*(&HybridAccess::styles))[m]; }
    static const char *keyword(PairHybrid *p, int m) { return (p->*(&HybridAccess::keywords))[m]; }
  };

  struct Snapshot {
    std::string name;
    Pair *pair;
    FixNeighHistory *fh;
    int dnum;
    std::vector<int> flags;
    std::vector<double> values;
    std::vector<double> t;
    void capture(std::vector<int> &fl, std::vector<double> &va) const
    {
      NeighList *list = pair->list;
      fl.clear();
      va.clear();
      for (int ii = 0; ii < list->inum; ii++) {
        const int i = list->ilist[ii], jnum = list->numneigh[i];
        fl.insert(fl.end(), fh->firstflag[i], fh->firstflag[i] + jnum);
        va.insert(va.end(), fh->firstvalue[i], fh->firstvalue[i] + dnum * jnum);
      }
    }
    void restore(const std::vector<int> &fl, const std::vector<double> &va) const
    {
      NeighList *list = pair->list;
      size_t pf = 0, pv = 0;
      for (int ii = 0; ii < list->inum; ii++) {
        const int i = list->ilist[ii], jnum = list->numneigh[i];
        memcpy(fh->firstflag[i], &fl[pf], sizeof(int) * jnum);
        memcpy(fh->firstvalue[i], &va[pv], sizeof(double) * dnum * jnum);
        pf += jnum;
        pv += (size_t) dnum * jnum;
      }
    }
  };

  void command(int narg, char **arg) override
  {
    if (narg < 1) error->all(FLERR, "Illegal pair_bench command");
    const bool save = strcmp(arg[0], "save") == 0;
    const int n = save ? 1 : utils::inumeric(FLERR, arg[0], false, lmp);
    bool use_states = false;
    int ref = 0, iarg = 1;
    if (narg > 1 && isdigit(arg[1][0])) ref = utils::inumeric(FLERR, arg[iarg++], false, lmp);
    std::string file;
    size_t flush = 0;
    while (iarg < narg) {
      if (strcmp(arg[iarg], "file") == 0 && iarg + 1 < narg) {
        file = arg[iarg + 1];
      } else if (strcmp(arg[iarg], "flush") == 0 && iarg + 1 < narg) {
        flush = (size_t) utils::numeric(FLERR, arg[iarg + 1], false, lmp) * 1024 * 1024;
      } else if (strcmp(arg[iarg], "states") == 0) {
        use_states = true;
        iarg -= 1;
      } else
        error->all(FLERR, "Illegal pair_bench command: {}", arg[iarg]);
      iarg += 2;
    }
    std::vector<char> junk(flush);
    volatile char *jp = junk.data();
    if (n < 1) error->all(FLERR, "pair_bench: N must be >= 1");
    std::vector<std::pair<std::string, Pair *>> pairs;
    if (auto *hy = dynamic_cast<PairHybrid *>(force->pair))
      for (int m = 0; m < HybridAccess::count(hy); m++)
        pairs.emplace_back(HybridAccess::keyword(hy, m), HybridAccess::style(hy, m));
    else
      pairs.emplace_back(force->pair_style, force->pair);
    std::vector<Snapshot> snap;
    for (auto &np : pairs) {
      Pair *p = np.second;
      FixNeighHistory *fh = nullptr;
      for (Fix *fix : modify->get_fix_by_style("^NEIGH_HISTORY")) {
        auto *h = dynamic_cast<FixNeighHistory *>(fix);
        if (h && h->pair == p) fh = h;
      }
      if (!fh || !p->list)
        error->all(FLERR, "pair_bench: {} is not a pair style with contact history (or no run 0)",
                   np.first);
      Snapshot s{np.first, p, fh, 0, {}, {}, std::vector<double>(n)};
      s.dnum = s.fh->get_dnum();
      s.capture(s.flags, s.values);
      snap.push_back(std::move(s));
    }
    const int nall = atom->nlocal + atom->nghost;
    const int ns = snap.size();
    auto grab = [&](std::vector<double> &dst, double **a) {
      dst.assign(&a[0][0], &a[0][0] + 3 * nall);
    };
    if (save) {
      // the state after a 'run 1': positions, velocities, angular velocities
      // (owned and ghost atoms) and every style's history; the list must be
      // the one of the states saved before (no neighbour list build between)
      State st;
      st.builds = neighbor->ncalls;
      grab(st.x, atom->x);
      grab(st.v, atom->v);
      grab(st.omega, atom->omega);
      for (auto &sn : snap) {
        st.flags.push_back(sn.flags);
        st.values.push_back(sn.values);
      }
      if (!saved.empty() &&
          (saved[0].builds != st.builds || saved[0].x.size() != st.x.size() ||
           saved[0].flags.size() != st.flags.size() ||
           saved[0].flags[0].size() != st.flags[0].size()))
        error->all(FLERR,
                   "pair_bench save: the atoms or the neighbour list changed since the "
                   "first saved state (a list build in between)");
      saved.push_back(std::move(st));
      utils::logmesg(lmp, "@PB saved state {}\n", saved.size());
      return;
    }
    if (use_states && saved.empty()) error->all(FLERR, "pair_bench states: no saved state");
    if (use_states &&
        (saved[0].builds != neighbor->ncalls || saved[0].x.size() != (size_t) 3 * nall ||
         saved[0].flags.size() != (size_t) ns || saved[0].flags[0].size() != snap[0].flags.size()))
      error->all(FLERR, "pair_bench states: the atoms or the neighbour list changed since save");
    if (ref < 0 || ref >= ns) error->all(FLERR, "pair_bench: reference index out of range");
    // the styles alternate call by call (order reversed every other call):
    // each sees the same machine on average, and adjacent calls' ratios
    // cancel the drift of the machine's speed
    for (int k = 0; k < n; k++)
      for (int q = 0; q < ns; q++) {
        const int qq = k % 2 ? ns - 1 - q : q;
        Snapshot &s = snap[qq];
        if (use_states) {
          // round k from saved state k % S: the branch predictor cannot
          // learn one call's branch pattern by heart
          const State &st = saved[k % saved.size()];
          memcpy(&atom->x[0][0], st.x.data(), sizeof(double) * 3 * nall);
          memcpy(&atom->v[0][0], st.v.data(), sizeof(double) * 3 * nall);
          memcpy(&atom->omega[0][0], st.omega.data(), sizeof(double) * 3 * nall);
          s.restore(st.flags[qq], st.values[qq]);
        } else
          s.restore(s.flags, s.values);
        // evict the caches: the other work of a step touches more memory
        // than the caches hold
        // (a read-modify-write of every line: a large memset writes around
        // the caches)
        for (size_t b = 0; b < flush; b += 64) jp[b] = jp[b] + 1;
        memset(&atom->f[0][0], 0, sizeof(double) * 3 * nall);
        if (atom->torque) memset(&atom->torque[0][0], 0, sizeof(double) * 3 * nall);
        const auto t0 = std::chrono::steady_clock::now();
        s.pair->compute(0, 0);
        const auto t1 = std::chrono::steady_clock::now();
        s.t[k] = std::chrono::duration<double, std::milli>(t1 - t0).count();
      }
    if (!file.empty() && comm->me == 0) {
      FILE *fp = fopen(file.c_str(), "w");
      if (!fp) error->one(FLERR, "pair_bench: cannot open {}", file);
      fprintf(fp, "# pair_bench: one row per round, the compute() time in ms of each style\n#");
      for (auto &s : snap) fprintf(fp, " %s", s.name.c_str());
      fprintf(fp, "\n");
      for (int k = 0; k < n; k++) {
        for (auto &s : snap) fprintf(fp, " %.6f", s.t[k]);
        fprintf(fp, "\n");
      }
      fclose(fp);
    }
    for (int q = 0; q < ns; q++) {
      Snapshot &s = snap[q];
      long contacts = 0;
      for (int v : s.flags) contacts += v != 0;
      std::vector<double> r(n), t = s.t;
      for (int k = 0; k < n; k++) r[k] = s.t[k] / snap[ref].t[k];
      std::sort(t.begin(), t.end());
      std::sort(r.begin(), r.end());
      if (comm->me == 0)
        utils::logmesg(lmp,
                       "@PB {} {} min_ms {:.4f} median_ms {:.4f} ratio_to_ref {:.4f} [{:.4f} "
                       "{:.4f}] neighbours {} contacts {} dnum {}\n",
                       q, s.name, t[0], t[n / 2], r[n / 2], r[n / 10], r[n - 1 - n / 10],
                       s.flags.size(), contacts, s.dnum);
    }
  }
};
Command *creator(LAMMPS *lmp)
{
  return new PairBench(lmp);
}
}    // namespace

extern "C" __attribute__((visibility("default"))) void lammpsplugin_init(void *lmp, void *handle,
                                                                         void *regfunc)
{
  lammpsplugin_t p;
  p.version = LAMMPS_VERSION;
  p.style = "command";
  p.name = "pair_bench";
  p.info = "pair compute timing harness";
  p.author = "MEMBRANE developers";
  p.creator.v1 = (lammpsplugin_factory1 *) &creator;
  p.handle = handle;
  (*(lammpsplugin_regfunc) regfunc)(&p, lmp);
}
