/*
 * ssi host: the drawing side of `ssi figures`, for the paper's figures
 * (figures.c) and those of declared models (dm_figures.c) alike: panels
 * drawn by gnuplot from one .gp script per panel (PNG + SVG, a few gnuplot
 * processes overlapping the computation), the CSV behind each panel, the
 * panels in captioned groups, panels skipped with a stated reason, and
 * DIR/index.html with all of them.
 */
#ifndef SSI_FIG_PLOT_H
#define SSI_FIG_PLOT_H

#include <stddef.h>

#include "output.h"

/* Colours of the palette (Okabe-Ito and black); a colour index wraps. */
#define SSI_PLOT_NCOLORS 7

/* One curve of a panel: the rows of ID.csv whose column 1 is series,
 * column col_y against col_x (1-based). */
typedef struct ssi_plot_line {
    int series;
    int col_x, col_y;
    char key[160];        /* gnuplot key, UTF-8 enhanced text            */
    int color, dash;
    int points;           /* enum ssi_plot_style                         */
} ssi_plot_line;

enum ssi_plot_style { SSI_PLOT_LINES = 0, SSI_PLOT_LINESPOINTS = 1, SSI_PLOT_POINTS = 2 };

typedef struct ssi_plot ssi_plot;

/* A figure set written into outdir (existing; outdir.h's temporary) by the
 * program gnuplot, which is probed first (`gnuplot -e exit`).  NULL after
 * one line on stderr. */
ssi_plot *ssi_plot_open(const char *outdir, const char *gnuplot);

/* Open DIR/ID.csv for writing (through a temporary, registered for the
 * clean-up of an interrupted run).  0, or -1 after one line. */
int ssi_plot_csv(ssi_plot *p, const char *id, ssi_out *out);

/* Start a group of panels with its title and HTML caption (ours: entities
 * and <sub> allowed); the following panels belong to it. */
void ssi_plot_group(ssi_plot *p, const char *title, const char *caption);
int ssi_plot_ngroups(const ssi_plot *p);
/* File the following panels under group g instead. */
void ssi_plot_set_group(ssi_plot *p, int g);

/* Draw DATA.csv (written and committed by the caller; data NULL: ID.csv)
 * as panel ID: writes ID.gp, starts gnuplot on it and adds the panel with
 * its HTML caption to the current group.  0, or -1 (the set has failed,
 * one line said why). */
int ssi_plot_panel(ssi_plot *p, const char *id, const char *data, const char *title,
                   const char *xlabel,
                   const char *ylabel, double xmin, double xmax, const ssi_plot_line *l,
                   int nl, const char *caption);

/* A panel that is not drawn, with the reason (plain text, one line): on
 * stderr unless quiet, and in index.html under the current group. */
void ssi_plot_skip(ssi_plot *p, const char *id, const char *reason, int quiet);

/* Panels drawn and skipped so far. */
int ssi_plot_panels(const ssi_plot *p);
int ssi_plot_skipped(const ssi_plot *p);

/* Has a file or gnuplot failed (then nothing more is drawn)?  And mark the
 * set failed, after the caller's own one-line message. */
int ssi_plot_failed(const ssi_plot *p);
void ssi_plot_fail(ssi_plot *p);

/* Wait for every gnuplot, write DIR/index.html (title the page's title,
 * intro the HTML paragraph before the groups) and free p.  0, or -1 when
 * anything failed. */
int ssi_plot_close(ssi_plot *p, const char *title, const char *intro);

#endif
