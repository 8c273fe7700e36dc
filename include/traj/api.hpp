#pragma once
// TRAJ_API marks the installed headers' namespaces (namespace traj TRAJ_API { ... }):
// what they declare is the library's interface, exported from a shared build
// (-DBUILD_SHARED_LIBS=ON), which compiles everything else with hidden visibility.
// A static build exports nothing either way. docs/library.md "Shared libraries".
#if defined(__GNUC__)
#define TRAJ_API __attribute__((visibility("default")))
#else
#define TRAJ_API
#endif
