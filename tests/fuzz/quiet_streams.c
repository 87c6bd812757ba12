/* The command-line fuzz targets' set-up (fuzz_options, fuzz_values): the
 * parser prints its errors (and --help), into /dev/null. Only the C
 * streams move (glibc's stdout and stderr are variables); file descriptors
 * 1 and 2 stay, for libFuzzer's and the sanitizers' reports. */
#include <stdio.h>
#include <stdlib.h>

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    FILE *quiet = fopen("/dev/null", "w");
    if (!quiet)
        abort();
    stdout = quiet;
    stderr = quiet;
    return 0;
}
