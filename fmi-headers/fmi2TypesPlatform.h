#ifndef fmi2TypesPlatform_h
#define fmi2TypesPlatform_h

/* Platform-dependent types of the FMI 2.0 interface (FMI 2.0 standard, section 2.1.2),
 * written for cluster-lpv from the standard's text. Default type settings: "default". */

#define fmi2TypesPlatform "default"

typedef void*           fmi2Component;             /* Pointer to FMU instance */
typedef void*           fmi2ComponentEnvironment;  /* Pointer to FMU environment */
typedef void*           fmi2FMUstate;              /* Pointer to internal FMU state */
typedef unsigned int    fmi2ValueReference;
typedef double          fmi2Real;
typedef int             fmi2Integer;
typedef int             fmi2Boolean;
typedef char            fmi2Char;
typedef const fmi2Char* fmi2String;
typedef char            fmi2Byte;

#define fmi2True  1
#define fmi2False 0

#endif /* fmi2TypesPlatform_h */
