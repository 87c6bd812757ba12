/* The progress bar: stderr only, and only when it is a terminal. */
#include <unistd.h>

#include "cli.h"

enum { BAR_WIDTH = 40 };

void cli_progress_start(cli_progress *p, const char *label, size_t total)
{
    p->label = label;
    p->total = total;
    p->last_percent = -1;
    p->active = total > 0 && isatty(STDERR_FILENO);
    cli_progress_update(p, 0);
}

void cli_progress_update(cli_progress *p, size_t done)
{
    if (!p->active)
        return;
    int percent = (int)(100.0 * (double)done / (double)p->total);
    percent = percent > 100 ? 100 : percent;
    if (percent == p->last_percent)
        return;
    p->last_percent = percent;
    int filled = percent * BAR_WIDTH / 100;
    fprintf(stderr, "\r%s [", p->label);
    for (int i = 0; i < BAR_WIDTH; i++)
        fputc(i < filled ? '#' : '.', stderr);
    fprintf(stderr, "] %3d%%", percent);
    fflush(stderr);
}

void cli_progress_end(cli_progress *p)
{
    if (!p->active)
        return;
    cli_progress_update(p, p->total);
    fputc('\n', stderr);
    p->active = 0;
}

void cli_progress_callback(size_t done, size_t total, void *ctx)
{
    cli_progress *bar = ctx;
    bar->total = total;
    cli_progress_update(bar, done);
}
