#pragma once
// One exception base with specific kinds; each public function says which it throws.
#include <stdexcept>
#include <string>

namespace halo {

/// Base of every error the render library reports.
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A file or a field in it cannot be used. The message names the file and/or the JSON path.
class InputError : public Error {
public:
    using Error::Error;
};

/// An OpenGL context cannot be made or lacks what the renderer needs.
class ContextError : public Error {
public:
    using Error::Error;
};

/// Rendering failed (shader compile, framebuffer incomplete, out of memory, limits exceeded).
class RenderError : public Error {
public:
    using Error::Error;
};

/// A long operation was cancelled by the user.
class Cancelled : public Error {
public:
    Cancelled() : Error("cancelled") {}
};

} // namespace halo
