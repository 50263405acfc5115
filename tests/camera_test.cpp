// SPDX-License-Identifier: MIT
// Cameras: look-at construction, the film-plane form, JSON round trip and refusal of degenerate cameras.
#include "lumigraph/core/camera.h"
#include "lumigraph/core/camera_json.h"
#include "lumigraph/core/error.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

using namespace lumigraph;

TEST(Camera, BenchmarkViewPutsTheFilmPlaneOnTheUvSquare) {
    const Camera c = benchmark_camera(512, 512);
    // Lower-left corner of the film is (-1,-1,0); one pixel is 2/512 wide.
    EXPECT_NEAR(c.film_origin.x, -1.0, 1e-12);
    EXPECT_NEAR(c.film_origin.y, -1.0, 1e-12);
    EXPECT_NEAR(c.film_origin.z, 0.0, 1e-12);
    EXPECT_NEAR(c.film_x.x, 2.0 / 512, 1e-12);
    EXPECT_NEAR(c.film_y.y, 2.0 / 512, 1e-12);
    // The ray through the top-right pixel centre reaches z = 0 just inside (1, 1).
    const Vec3 r = c.ray_direction(511.5, 511.5);
    const double lambda = -c.eye.z / r.z;
    EXPECT_NEAR(c.eye.x + lambda * r.x, 1.0 - 1.0 / 512, 1e-12);
}

TEST(Camera, JsonRoundTripIsExactInFilmPlaneForm) {
    const Camera c = Camera::look_at({0.3, -0.2, 2.5}, {0.1, 0.0, -0.2}, {0, 1, 0}, 40, 320, 200);
    const Camera d = camera_from_json(camera_to_json(c), "test");
    EXPECT_EQ(c.eye, d.eye);
    EXPECT_EQ(c.film_origin, d.film_origin);
    EXPECT_EQ(c.film_x, d.film_x);
    EXPECT_EQ(c.film_y, d.film_y);
    EXPECT_EQ(c.width, d.width);
}

TEST(Camera, LookAtJsonMatchesConstructor) {
    const auto j =
        nlohmann::json::parse(R"({"eye":[0,0,3],"look_at":[0,0,0],"up":[0,1,0],"fov_deg":36,"width":64,"height":32})");
    const Camera c = camera_from_json(j, "test");
    const Camera d = Camera::look_at({0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 36, 64, 32);
    EXPECT_EQ(c.film_origin, d.film_origin);
    EXPECT_EQ(c.width, 64);
    EXPECT_EQ(c.height, 32);
}

TEST(Camera, DegenerateCamerasAreRefusedWithTheField) {
    auto refuse = [](const char* text, const char* needle) {
        try {
            camera_from_json(nlohmann::json::parse(text), "cam.json");
            ADD_FAILURE() << "accepted " << text;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("cam.json"), std::string::npos) << e.what();
        }
    };
    refuse(R"({"eye":[0,0,3],"look_at":[0,0,0],"fov_deg":0,"width":8,"height":8})", "fov_deg");
    refuse(R"({"eye":[0,0,3],"look_at":[0,0,0],"fov_deg":180,"width":8,"height":8})", "fov_deg");
    refuse(R"({"eye":[0,0,3],"look_at":[0,0,0],"fov_deg":30,"width":0,"height":8})", "width");
    refuse(R"({"eye":[0,0,3],"look_at":[0,0,3],"fov_deg":30,"width":8,"height":8})", "coincide");
    refuse(R"({"eye":[0,0,3],"look_at":[0,0,0],"up":[0,0,1],"fov_deg":30,"width":8,"height":8})", "parallel");
    refuse(R"({"eye":[0,0],"look_at":[0,0,0],"fov_deg":30,"width":8,"height":8})", "eye");
    refuse(R"({"eye":[0,0,3],"film_origin":[0,0,0],"film_x":[1,0,0],"film_y":[2,0,0],"width":8,"height":8})",
           "parallel");
    refuse(R"([1,2])", "object");
}
