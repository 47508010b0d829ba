// WFC_API marks the functions the wfc libraries export. The libraries are
// compiled with hidden visibility (-fvisibility=hidden), so a shared build
// (BUILD_SHARED_LIBS) exports the public API and nothing else.
#pragma once

#if defined(_WIN32)
#if defined(WFC_BUILDING_SHARED)
#define WFC_API __declspec(dllexport)
#elif defined(WFC_USING_SHARED)
#define WFC_API __declspec(dllimport)
#else
#define WFC_API
#endif
#else
#define WFC_API __attribute__((visibility("default")))
#endif
