/*
 * ssi host: subcommands implemented outside ssi.c.  Each takes argv with
 * argv[0] = the subcommand name, parses its own options with getopt_long
 * (resetting optind = 1 itself) and returns the process exit status.
 * A feature's cmake/<feature>.cmake adds the source to target `ssi` and
 * defines SSI_HAVE_CMD_<NAME> so the dispatcher in ssi.c lists it.
 */
#ifndef SSI_COMMANDS_H
#define SSI_COMMANDS_H

int ssi_cmd_spectrum(int argc, char **argv); /* SSI_HAVE_CMD_SPECTRUM */
int ssi_cmd_peak(int argc, char **argv);     /* SSI_HAVE_CMD_PEAK     */
int ssi_cmd_figures(int argc, char **argv);  /* SSI_HAVE_CMD_FIGURES  */
int ssi_cmd_findings(int argc, char **argv); /* SSI_HAVE_CMD_FINDINGS */
int ssi_cmd_verify(int argc, char **argv);   /* SSI_HAVE_CMD_VERIFY   */
int ssi_cmd_study(int argc, char **argv);    /* SSI_HAVE_CMD_STUDY    */

#endif
