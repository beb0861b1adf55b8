/*
 * ssi host: `ssi spectrum --model NAME --grid a:b:n` for any declared model
 * (dm_spectrum.c).
 */
#ifndef SSI_DM_SPECTRUM_H
#define SSI_DM_SPECTRUM_H

/* The command; returns its exit status (options.h). */
int ssi_dm_cmd_spectrum(const char *model, int argc, char **argv);

#endif
