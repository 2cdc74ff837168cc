/* How much of a core the machine takes away, and in what pieces (issue 15): spins for
   SECONDS reading the monotonic clock and sums the gaps between two readings of 10 us or
   more (the time the process did not run: interrupts, the hypervisor, other tasks), by
   size.  bench/cpu_gaps.sh runs one on each core at once.

     cpu_gaps SECONDS LABEL
*/
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main(int argc, char **argv)
{
  if (argc != 3) {
    fprintf(stderr, "usage: cpu_gaps SECONDS LABEL\n");
    return 1;
  }
  const double duration = atof(argv[1]);
  const double limits[4] = {1e-4, 1e-3, 1e-2, 1e30};    // bins [10 us, 100 us) ... [10 ms, inf)
  double lost[4] = {0, 0, 0, 0};
  long count[4] = {0, 0, 0, 0};
  const double start = now();
  double previous = start, t;
  while ((t = now()) - start < duration) {
    const double gap = t - previous;
    previous = t;
    if (gap < 1e-5) continue;
    int bin = 0;
    while (gap >= limits[bin]) bin++;
    lost[bin] += gap;
    count[bin]++;
  }
  const double elapsed = t - start;
  printf("%s: %.2f %% of %.1f s lost in gaps >= 10 us: 10-100 us %ld (%.1f ms), 0.1-1 ms %ld "
         "(%.1f ms), 1-10 ms %ld (%.1f ms), >= 10 ms %ld (%.1f ms)\n",
         argv[2], 100 * (lost[0] + lost[1] + lost[2] + lost[3]) / elapsed, elapsed, count[0],
         1e3 * lost[0], count[1], 1e3 * lost[1], count[2], 1e3 * lost[2], count[3], 1e3 * lost[3]);
  return 0;
}
