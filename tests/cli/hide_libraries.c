// An rtld-audit(7) library that hides shared libraries from the dynamic loader, to run a program
// as on a machine where they are not installed, unprivileged and without a container:
//   LD_AUDIT=libfx9_hide_libraries.so FX9_HIDE=libOSMesa.so:libEGL.so:libGL.so PROGRAM ...
// Every search for an object whose file name starts with one of the colon-separated prefixes
// finds nothing: a DT_NEEDED entry of the program or of any library it loads fails to load, and
// so does dlopen, whatever path, LD_LIBRARY_PATH or ld.so.cache entry would have found it. The
// environment is inherited, so the program's children (fx9's compiler processes, the GL tools)
// are audited too.
#include <link.h>
#include <stdlib.h>
#include <string.h>

unsigned int la_version(unsigned int version) { return version; }

char* la_objsearch(const char* name, uintptr_t* cookie, unsigned int flag) {
  (void)cookie;
  (void)flag;
  const char* base = strrchr(name, '/');
  base = base ? base + 1 : name;
  for (const char* hide = getenv("FX9_HIDE"); hide && *hide;) {
    const char* end = strchr(hide, ':');
    size_t n = end ? (size_t)(end - hide) : strlen(hide);
    if (n > 0 && strncmp(base, hide, n) == 0) return NULL;  // "not here", for every candidate
    hide = end ? end + 1 : NULL;
  }
  return (char*)name;
}
