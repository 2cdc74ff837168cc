/* MPI call counter for the benchmarks (issue 15): a PMPI interposer, loaded with LD_PRELOAD
   under mpirun, that counts per rank the calls of the MPI functions LAMMPS and SDPH use
   (collectives, point-to-point, waits) and the elements they carry, and writes them at
   MPI_Finalize to PREFIX.<rank> (PREFIX: $MPI_CALL_COUNT_OUT, default mpi_call_count).
   Counts, not timings: deterministic for a deterministic run, so they compare two builds on
   a shared machine.  The wall time inside the calls is written too (timing: indicative only
   on a shared machine; the rank that waits longer at the same calls is the faster one).

   With MPI_CALL_COUNT_STACKS=1 each call is also counted by its call stack (the return
   addresses inside the main executable, as offsets from its load address, up to kDepth
   frames): bench/mpi_call_count.py resolves them with addr2line and splits the counts by
   solver phase.  With MPI_CALL_COUNT_TRACE=1 (stacks implied) every synchronising call (the
   collectives and the completions: Wait*, Recv, Sendrecv) is also written in order, with its
   stack and its wall time, to PREFIX.<rank>.trace: the two ranks make the same calls in the
   same order, so per call the shorter of the two ranks' times is the cost of the
   synchronisation itself (latency, transfer) and the rest of the longer one is waiting for
   the other rank (load imbalance, or a rank descheduled on a shared machine).

   Built by bench/mpi_call_count.sh:  mpicc -shared -fPIC -O2 -o libmpi_call_count.so
   bench/mpi_call_count.c -ldl                                                              */
#define _GNU_SOURCE
#include <execinfo.h>
#include <link.h>
#include <mpi.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum {
  kAllreduce, kReduce, kBcast, kBarrier, kAllgather, kAllgatherv, kGather, kGatherv,
  kScatterv, kAlltoall, kAlltoallv, kScan, kExscan, kSendrecv, kSend, kRsend, kRecv, kIsend,
  kIrsend, kIrecv, kWait, kWaitall, kWaitany, kTest, kProbe, kIprobe, kNumCalls
};
static const char *const kNames[kNumCalls] = {
    "Allreduce", "Reduce", "Bcast", "Barrier", "Allgather", "Allgatherv", "Gather",
    "Gatherv", "Scatterv", "Alltoall", "Alltoallv", "Scan", "Exscan", "Sendrecv", "Send",
    "Rsend", "Recv", "Isend", "Irsend", "Irecv", "Wait", "Waitall", "Waitany", "Test",
    "Probe", "Iprobe"};

static long long calls[kNumCalls], elements[kNumCalls];
static double seconds[kNumCalls];    /* wall time inside the calls */

/* --- call stacks ---------------------------------------------------------------------- */
enum { kDepth = 24, kSlots = 1 << 14 };
struct Stack {
  int call, depth;
  long long count;
  double seconds;
  uintptr_t frame[kDepth];
};
static struct Stack *stacks;    /* open addressing, kSlots entries */
static int stacks_on = -1, stacks_full, trace_on;
struct Event {
  int slot;    /* the stack's slot, -1 if dropped */
  float seconds;
};
static struct Event *trace;
static size_t trace_n, trace_cap;
static uintptr_t exe_lo, exe_hi, exe_base;

static int find_exe(struct dl_phdr_info *info, size_t size, void *data)
{
  (void) size;
  (void) data;
  /* the first object listed is the main program */
  exe_base = info->dlpi_addr;
  exe_lo = UINTPTR_MAX;
  exe_hi = 0;
  for (int i = 0; i < info->dlpi_phnum; i++) {
    const ElfW(Phdr) *ph = &info->dlpi_phdr[i];
    if (ph->p_type != PT_LOAD) continue;
    const uintptr_t lo = info->dlpi_addr + ph->p_vaddr, hi = lo + ph->p_memsz;
    if (lo < exe_lo) exe_lo = lo;
    if (hi > exe_hi) exe_hi = hi;
  }
  return 1;
}

static int record_stack(int call, double dt)
{
  if (stacks_on < 0) {
    const char *env = getenv("MPI_CALL_COUNT_STACKS");
    const char *tr = getenv("MPI_CALL_COUNT_TRACE");
    trace_on = tr && tr[0] == '1';
    stacks_on = (env && env[0] == '1') || trace_on;
    if (stacks_on) {
      stacks = calloc(kSlots, sizeof(struct Stack));
      dl_iterate_phdr(find_exe, NULL);
      if (!stacks) stacks_on = 0;
    }
  }
  if (!stacks_on) return -1;
  void *raw[kDepth + 2];
  const int n = backtrace(raw, kDepth + 2);
  struct Stack key;
  memset(&key, 0, sizeof key);
  key.call = call;
  for (int i = 2; i < n && key.depth < kDepth; i++) {    /* skip this function and the wrapper */
    const uintptr_t a = (uintptr_t) raw[i];
    if (a >= exe_lo && a < exe_hi) key.frame[key.depth++] = a - exe_base - 1;    /* the call */
  }
  uint64_t h = 1469598103934665603ull ^ (uint64_t) call;
  for (int i = 0; i < key.depth; i++) h = (h ^ key.frame[i]) * 1099511628211ull;
  for (unsigned probe = 0; probe < kSlots; probe++) {
    struct Stack *s = &stacks[(h + probe) & (kSlots - 1)];
    if (s->count == 0) {
      *s = key;
      s->count = 1;
      s->seconds = dt;
      return (int) ((h + probe) & (kSlots - 1));
    }
    if (s->call == call && s->depth == key.depth &&
        memcmp(s->frame, key.frame, sizeof(uintptr_t) * key.depth) == 0) {
      s->count++;
      s->seconds += dt;
      return (int) ((h + probe) & (kSlots - 1));
    }
  }
  stacks_full++;
  return -1;
}

static int synchronises(int call)
{
  return call != kSend && call != kRsend && call != kIsend && call != kIrsend &&
      call != kIrecv && call != kTest && call != kIprobe;
}

static void count(int call, long long n, double t0)
{
  const double dt = PMPI_Wtime() - t0;
  calls[call]++;
  elements[call] += n;
  seconds[call] += dt;
  const int slot = record_stack(call, dt);
  if (!trace_on || !synchronises(call)) return;
  if (trace_n == trace_cap) {
    const size_t cap = trace_cap ? 2 * trace_cap : 1 << 16;
    struct Event *grown = realloc(trace, cap * sizeof(struct Event));
    if (!grown) {
      trace_on = 0;
      return;
    }
    trace = grown;
    trace_cap = cap;
  }
  trace[trace_n].slot = slot;
  trace[trace_n++].seconds = (float) dt;
}

/* --- the wrappers --------------------------------------------------------------------- */
int MPI_Allreduce(const void *s, void *r, int n, MPI_Datatype t, MPI_Op op, MPI_Comm c)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Allreduce(s, r, n, t, op, c);
  count(kAllreduce, n, t0);
  return rc;
}
int MPI_Reduce(const void *s, void *r, int n, MPI_Datatype t, MPI_Op op, int root, MPI_Comm c)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Reduce(s, r, n, t, op, root, c);
  count(kReduce, n, t0);
  return rc;
}
int MPI_Bcast(void *b, int n, MPI_Datatype t, int root, MPI_Comm c)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Bcast(b, n, t, root, c);
  count(kBcast, n, t0);
  return rc;
}
int MPI_Barrier(MPI_Comm c)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Barrier(c);
  count(kBarrier, 0, t0);
  return rc;
}
int MPI_Allgather(const void *s, int sn, MPI_Datatype st, void *r, int rn, MPI_Datatype rt,
                  MPI_Comm c)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Allgather(s, sn, st, r, rn, rt, c);
  count(kAllgather, sn, t0);
  return rc;
}
int MPI_Allgatherv(const void *s, int sn, MPI_Datatype st, void *r, const int rn[],
                   const int displs[], MPI_Datatype rt, MPI_Comm c)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Allgatherv(s, sn, st, r, rn, displs, rt, c);
  count(kAllgatherv, sn, t0);
  return rc;
}
int MPI_Gather(const void *s, int sn, MPI_Datatype st, void *r, int rn, MPI_Datatype rt,
               int root, MPI_Comm c)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Gather(s, sn, st, r, rn, rt, root, c);
  count(kGather, sn, t0);
  return rc;
}
int MPI_Gatherv(const void *s, int sn, MPI_Datatype st, void *r, const int rn[],
                const int displs[], MPI_Datatype rt, int root, MPI_Comm c)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Gatherv(s, sn, st, r, rn, displs, rt, root, c);
  count(kGatherv, sn, t0);
  return rc;
}
int MPI_Scatterv(const void *s, const int sn[], const int displs[], MPI_Datatype st, void *r,
                 int rn, MPI_Datatype rt, int root, MPI_Comm c)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Scatterv(s, sn, displs, st, r, rn, rt, root, c);
  count(kScatterv, rn, t0);
  return rc;
}
int MPI_Alltoall(const void *s, int sn, MPI_Datatype st, void *r, int rn, MPI_Datatype rt,
                 MPI_Comm c)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Alltoall(s, sn, st, r, rn, rt, c);
  count(kAlltoall, sn, t0);
  return rc;
}
int MPI_Alltoallv(const void *s, const int sn[], const int sd[], MPI_Datatype st, void *r,
                  const int rn[], const int rd[], MPI_Datatype rt, MPI_Comm c)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Alltoallv(s, sn, sd, st, r, rn, rd, rt, c);
  count(kAlltoallv, 0, t0);
  return rc;
}
int MPI_Scan(const void *s, void *r, int n, MPI_Datatype t, MPI_Op op, MPI_Comm c)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Scan(s, r, n, t, op, c);
  count(kScan, n, t0);
  return rc;
}
int MPI_Exscan(const void *s, void *r, int n, MPI_Datatype t, MPI_Op op, MPI_Comm c)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Exscan(s, r, n, t, op, c);
  count(kExscan, n, t0);
  return rc;
}
int MPI_Sendrecv(const void *s, int sn, MPI_Datatype st, int dest, int stag, void *r, int rn,
                 MPI_Datatype rt, int src, int rtag, MPI_Comm c, MPI_Status *status)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Sendrecv(s, sn, st, dest, stag, r, rn, rt, src, rtag, c, status);
  count(kSendrecv, sn, t0);
  return rc;
}
int MPI_Send(const void *b, int n, MPI_Datatype t, int dest, int tag, MPI_Comm c)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Send(b, n, t, dest, tag, c);
  count(kSend, n, t0);
  return rc;
}
int MPI_Rsend(const void *b, int n, MPI_Datatype t, int dest, int tag, MPI_Comm c)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Rsend(b, n, t, dest, tag, c);
  count(kRsend, n, t0);
  return rc;
}
int MPI_Recv(void *b, int n, MPI_Datatype t, int src, int tag, MPI_Comm c, MPI_Status *status)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Recv(b, n, t, src, tag, c, status);
  count(kRecv, n, t0);
  return rc;
}
int MPI_Isend(const void *b, int n, MPI_Datatype t, int dest, int tag, MPI_Comm c,
              MPI_Request *req)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Isend(b, n, t, dest, tag, c, req);
  count(kIsend, n, t0);
  return rc;
}
int MPI_Irsend(const void *b, int n, MPI_Datatype t, int dest, int tag, MPI_Comm c,
               MPI_Request *req)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Irsend(b, n, t, dest, tag, c, req);
  count(kIrsend, n, t0);
  return rc;
}
int MPI_Irecv(void *b, int n, MPI_Datatype t, int src, int tag, MPI_Comm c, MPI_Request *req)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Irecv(b, n, t, src, tag, c, req);
  count(kIrecv, n, t0);
  return rc;
}
int MPI_Wait(MPI_Request *req, MPI_Status *status)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Wait(req, status);
  count(kWait, 1, t0);
  return rc;
}
int MPI_Waitall(int n, MPI_Request reqs[], MPI_Status statuses[])
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Waitall(n, reqs, statuses);
  count(kWaitall, n, t0);
  return rc;
}
int MPI_Waitany(int n, MPI_Request reqs[], int *index, MPI_Status *status)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Waitany(n, reqs, index, status);
  count(kWaitany, n, t0);
  return rc;
}
int MPI_Test(MPI_Request *req, int *flag, MPI_Status *status)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Test(req, flag, status);
  count(kTest, 1, t0);
  return rc;
}
int MPI_Probe(int src, int tag, MPI_Comm c, MPI_Status *status)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Probe(src, tag, c, status);
  count(kProbe, 0, t0);
  return rc;
}
int MPI_Iprobe(int src, int tag, MPI_Comm c, int *flag, MPI_Status *status)
{
  const double t0 = PMPI_Wtime();
  const int rc = PMPI_Iprobe(src, tag, c, flag, status);
  count(kIprobe, 0, t0);
  return rc;
}

/* --- the report ----------------------------------------------------------------------- */
int MPI_Finalize(void)
{
  int rank = 0;
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const char *prefix = getenv("MPI_CALL_COUNT_OUT");
  char path[4096];
  snprintf(path, sizeof path, "%s.%d", prefix && prefix[0] ? prefix : "mpi_call_count", rank);
  FILE *out = fopen(path, "w");
  if (!out) {
    fprintf(stderr, "mpi_call_count: cannot write %s\n", path);
    return PMPI_Finalize();
  }
  fprintf(out, "# mpi_call_count rank %d: total <call> <calls> <elements> <seconds>; stack "
               "<call> <calls> <seconds> <slot> <frame offsets in the executable, innermost first>\n",
          rank);
  for (int k = 0; k < kNumCalls; k++)
    if (calls[k])
      fprintf(out, "total %s %lld %lld %.6f\n", kNames[k], calls[k], elements[k], seconds[k]);
  if (stacks_on > 0) {
    for (unsigned i = 0; i < kSlots; i++) {
      const struct Stack *s = &stacks[i];
      if (!s->count) continue;
      fprintf(out, "stack %s %lld %.6f %u", kNames[s->call], s->count, s->seconds, i);
      for (int f = 0; f < s->depth; f++) fprintf(out, " %lx", (unsigned long) s->frame[f]);
      fputc('\n', out);
    }
    if (stacks_full) fprintf(out, "stacks_dropped %d\n", stacks_full);
  }
  fclose(out);
  if (trace_on) {
    snprintf(path, sizeof path, "%s.%d.trace", prefix && prefix[0] ? prefix : "mpi_call_count",
             rank);
    FILE *tf = fopen(path, "w");
    if (tf) {
      for (size_t i = 0; i < trace_n; i++)
        fprintf(tf, "%d %.3e\n", trace[i].slot, (double) trace[i].seconds);
      fclose(tf);
    }
  }
  return PMPI_Finalize();
}
