/* exetime.c: runs one command and appends its wall time in seconds to the file named by the environment
 * variable EXETIME_LOG.
 *
 * The driver sets AUTO_COMMAND_PREFIX to this program, and AUTO's Python interface then starts every AUTO
 * executable through it (AUTO pipes the constants and the start solution to the executable's standard
 * input, which the child inherits). The log separates the time spent in AUTO's own computation (the
 * executable: reading its input, continuing, writing fort.7/8/9) from the time of AUTO's Python layer
 * (writing the input, parsing the output files), which is in the driver's wall time but not here. One fork
 * and exec per run is the whole overhead, well under a millisecond. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char** argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: exetime COMMAND [ARGS...]  (time appended to $EXETIME_LOG)\n");
    return 2;
  }
  const double start = now();
  const pid_t child = fork();
  if (child < 0) {
    perror("exetime: fork");
    return 2;
  }
  if (child == 0) {
    execvp(argv[1], argv + 1);
    perror("exetime: exec");
    _exit(127);
  }
  int status = 0;
  if (waitpid(child, &status, 0) < 0) {
    perror("exetime: waitpid");
    return 2;
  }
  const double elapsed = now() - start;
  const char* log = getenv("EXETIME_LOG");
  if (log != NULL && log[0] != '\0') {
    FILE* f = fopen(log, "a");
    if (f != NULL) {
      fprintf(f, "%.9f\n", elapsed);
      fclose(f);
    }
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}
