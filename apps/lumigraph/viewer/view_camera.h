// SPDX-License-Identifier: MIT
// The viewer's camera as a user moves it (world space): an eye orbiting a look-at point, and the controls 3D tools
// share (orbit, pan, dolly, fly). Knows no window: the viewer feeds it pixel and time deltas.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/core/vec.h"
#include "lumigraph/lightfield/light_field.h"

namespace lumigraph::viewer {

struct ViewCamera {
    Vec3 eye;
    Vec3 look_at;
    Vec3 up{0, 1, 0};
    double fov_deg = 36;
    double focal_plane_z = 0; ///< the lens (camera.h): slab space
    double aperture = 0;      ///< ST node spacings, 0 or 1..max_aperture

    /// The light field's default view: on slab 0's axis (through the ST centre) at the distance that frames its UV
    /// square in `fov_deg`, looking at the UV centre, slab 0's +y up (the first camera of `lumigraph path orbit`
    /// without the orbit's offset).
    static ViewCamera default_for(const LightField& light_field, double fov_deg);

    /// The camera at `width` x `height` pixels (Camera::look_at) with the view's lens.
    Camera camera(int width, int height) const;

    /// Left-drag: turns the eye around the look-at point, `dx` pixels about `up`, `dy` about the view's right axis,
    /// half a turn per window `height`; the eye stays off the up axis (within 1 degree of it at most).
    void orbit(double dx, double dy, int height);
    /// Right-drag: moves eye and look-at together so the point under the cursor on the look-at plane follows it.
    void pan(double dx, double dy, int height);
    /// Scroll: the eye's distance to the look-at point times 0.9 per step forward (`steps` > 0 nearer).
    void dolly(double steps);
    /// WASD/QE: eye and look-at move along the view (forward), right and up axes by `forward`, `right`, `upward`
    /// (each -1..1) times half the look-at distance per second for `seconds`.
    void fly(double forward, double right, double upward, double seconds);

    double distance() const { return length(look_at - eye); }
    bool operator==(const ViewCamera&) const = default;
};

/// [ and ]: the focal plane z moved by `direction` (+1 or -1) times st_z / 20, kept in [-2 st_z, 0.9 st_z]; a step
/// that lands within st_z / 1e6 of the UV plane lands on it exactly (the plain lookup, today's bits).
double lens_focal_step(double focal_plane_z, double st_z, int direction);
/// , and .: the aperture one step down or up: 0 -> 1 -> 1.5 -> ... -> 8 and back (below 1: 0, the basis itself).
double lens_aperture_step(double aperture, int direction);
/// The aperture slider's value as an aperture: below 1 snaps to 0 or 1, whichever is nearer.
double lens_aperture_of_slider(double value);

/// True if `a` and `b` are the same camera, field for field (the same rays, the same size, the same lens).
bool same_camera(const Camera& a, const Camera& b);

} // namespace lumigraph::viewer
