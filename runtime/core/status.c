/*
 * ssi core: human-readable text for the status codes, so that every
 * front end reports the same message for the same failure.
 */
#include "ssi_core.h"

const char *ssi_strerror(int status)
{
    switch (status) {
    case SSI_SUCCESS:    return "success";
    case SSI_CONTINUE:   return "iteration not finished yet";
    case SSI_EBADPARAM:  return "a parameter is out of range or not finite";
    case SSI_ESINGULAR:  return "the Jacobian is singular to working precision";
    case SSI_EMAXITER:   return "iteration limit reached without convergence";
    case SSI_ENOPROG:    return "line search could not reduce the residual";
    case SSI_ENONFINITE: return "residual or iterate became NaN or infinite";
    case SSI_EBADMODEL:  return "model is unusable (sizes or missing function)";
    case SSI_ESTEP:      return "continuation step size underflow";
    default:             return "unknown status";
    }
}

/* Short, stable names for CSV status columns; ssi_strerror gives the
 * sentence for diagnostics. */
const char *ssi_status_name(int status)
{
    switch (status) {
    case SSI_SUCCESS:    return "ok";
    case SSI_CONTINUE:   return "not_finished";
    case SSI_EBADPARAM:  return "bad_param";
    case SSI_ESINGULAR:  return "singular";
    case SSI_EMAXITER:   return "no_convergence";
    case SSI_ENOPROG:    return "no_progress";
    case SSI_ENONFINITE: return "nonfinite";
    case SSI_EBADMODEL:  return "bad_model";
    case SSI_ESTEP:      return "step_underflow";
    default:             return "error";
    }
}
