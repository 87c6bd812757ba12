/* glint/export.h — how glint's public functions are marked.
 *
 * GLINT_API marks a function that the shared library exports: the library
 * is built with hidden visibility, so only the declarations that carry it
 * are reachable from outside. Programs that use glint see it as nothing.
 * GLINT_DEPRECATED(msg) marks an old name kept for one minor release after
 * a rename: a call compiles and behaves as the new name's does, with a
 * warning that quotes msg (the name to use instead).
 */
#ifndef GLINT_EXPORT_H
#define GLINT_EXPORT_H

#if defined(GLINT_BUILDING) && defined(__GNUC__)
#define GLINT_API __attribute__((visibility("default")))
#else
#define GLINT_API
#endif

#if defined(__GNUC__)
#define GLINT_DEPRECATED(msg) __attribute__((deprecated(msg)))
#elif defined(_MSC_VER)
#define GLINT_DEPRECATED(msg) __declspec(deprecated(msg))
#else
#define GLINT_DEPRECATED(msg)
#endif

#endif
