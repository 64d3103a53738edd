// Clang's thread-safety analysis attributes (-Wthread-safety), as Abseil's
// thread_annotations.h and the clang manual ("Thread Safety Analysis") name
// them. Other compilers see nothing. The analysis is checked by the clang
// build of scripts/sanitize.sh tsa (-Werror=thread-safety).
//
// GUARDED_BY(mu)       the member is read and written only with mu held
// PT_GUARDED_BY(mu)    what the pointer points to, likewise
// REQUIRES(mu)         the caller holds mu
// EXCLUDES(mu)         the caller does not hold mu (the function takes it)
// ACQUIRE / RELEASE    the function takes / gives back the capability
// CAPABILITY(name)     the class is a lock; SCOPED_CAPABILITY: an RAII holder
//
// Abseil's internal thread_annotations.h (included through gRPC's headers)
// defines some of the same names with the same attributes; whichever header
// comes first defines them.
//
// Thread safety: macros only.
#pragma once

#if defined(__clang__)
#define SWINGPLATE_THREAD_ANNOTATION(x) __attribute__((x))
#else
#define SWINGPLATE_THREAD_ANNOTATION(x)
#endif

#ifndef CAPABILITY
#define CAPABILITY(x) SWINGPLATE_THREAD_ANNOTATION(capability(x))
#endif
#ifndef SCOPED_CAPABILITY
#define SCOPED_CAPABILITY SWINGPLATE_THREAD_ANNOTATION(scoped_lockable)
#endif
#ifndef GUARDED_BY
#define GUARDED_BY(x) SWINGPLATE_THREAD_ANNOTATION(guarded_by(x))
#endif
#ifndef PT_GUARDED_BY
#define PT_GUARDED_BY(x) SWINGPLATE_THREAD_ANNOTATION(pt_guarded_by(x))
#endif
#ifndef ACQUIRED_BEFORE
#define ACQUIRED_BEFORE(...) SWINGPLATE_THREAD_ANNOTATION(acquired_before(__VA_ARGS__))
#endif
#ifndef ACQUIRED_AFTER
#define ACQUIRED_AFTER(...) SWINGPLATE_THREAD_ANNOTATION(acquired_after(__VA_ARGS__))
#endif
#ifndef REQUIRES
#define REQUIRES(...) SWINGPLATE_THREAD_ANNOTATION(requires_capability(__VA_ARGS__))
#endif
#ifndef ACQUIRE
#define ACQUIRE(...) SWINGPLATE_THREAD_ANNOTATION(acquire_capability(__VA_ARGS__))
#endif
#ifndef RELEASE
#define RELEASE(...) SWINGPLATE_THREAD_ANNOTATION(release_capability(__VA_ARGS__))
#endif
#ifndef EXCLUDES
#define EXCLUDES(...) SWINGPLATE_THREAD_ANNOTATION(locks_excluded(__VA_ARGS__))
#endif
#ifndef ASSERT_CAPABILITY
#define ASSERT_CAPABILITY(x) SWINGPLATE_THREAD_ANNOTATION(assert_capability(x))
#endif
#ifndef RETURN_CAPABILITY
#define RETURN_CAPABILITY(x) SWINGPLATE_THREAD_ANNOTATION(lock_returned(x))
#endif
#ifndef NO_THREAD_SAFETY_ANALYSIS
#define NO_THREAD_SAFETY_ANALYSIS SWINGPLATE_THREAD_ANNOTATION(no_thread_safety_analysis)
#endif
