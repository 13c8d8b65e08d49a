// Frames and signed projections (METHOD.md §2).
#include <triaxcal/engine/frames.hpp>

#include <Eigen/LU>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>

namespace triaxcal::engine {

Eigen::Matrix3d rotation_matrix(double tilt_rad, double rotation_rad) {
    const double ca = std::cos(tilt_rad), sa = std::sin(tilt_rad);
    const double cw = std::cos(rotation_rad), sw = std::sin(rotation_rad);
    // R_y(α)·R_z(ω) multiplied out; the columns are x_M, y_M, z_M of METHOD.md §2.
    Eigen::Matrix3d r;
    r << ca * cw, -ca * sw, sa, //
        sw, cw, 0.0,            //
        -sa * cw, sa * sw, ca;
    return r;
}

Eigen::Matrix3d mounting_matrix(const Mounting& mounting) {
    return rotation_matrix(deg_to_rad(mounting.tilt_deg), deg_to_rad(mounting.rotation_deg)) *
           mounting.axes;
}

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) {
        s.remove_prefix(1);
    }
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) {
        s.remove_suffix(1);
    }
    return s;
}

constexpr std::array<const char*, 3> axis_names{"x", "y", "z"};

// Joins the parts by appending (GCC 12 at -O3 reports a false -Wrestrict on "literal" + string).
template <class... Parts> std::string concat(const Parts&... parts) {
    std::string s;
    (s.append(parts), ...);
    return s;
}

} // namespace

Result<Eigen::Matrix3d> parse_axis_permutation(std::string_view spec) {
    std::string quoted(1, '"'); // appended, not prepended: GCC 12 -Wrestrict false positive
    quoted.append(spec).push_back('"');
    std::array<std::string_view, 3> tokens;
    std::size_t count = 0;
    std::string_view rest = spec;
    while (true) {
        const std::size_t comma = rest.find(',');
        const std::string_view token = trim(rest.substr(0, comma));
        if (count < 3) {
            tokens[count] = token;
        }
        ++count;
        if (comma == std::string_view::npos) {
            break;
        }
        rest.remove_prefix(comma + 1);
    }
    if (count != 3) {
        return make_error(concat("axis permutation ", quoted, " has ", std::to_string(count),
                                 count == 1 ? " entry" : " entries",
                                 ": expected three comma-separated axes, one per sensor axis, "
                                 "e.g. \"x,y,z\" or \"x,-y,-z\""));
    }

    Eigen::Matrix3d axes = Eigen::Matrix3d::Zero();
    std::array<int, 3> used_by{-1, -1, -1};
    for (std::size_t j = 0; j < 3; ++j) {
        std::string_view token = tokens[j];
        double sign = 1.0;
        if (!token.empty() && (token.front() == '-' || token.front() == '+')) {
            sign = token.front() == '-' ? -1.0 : 1.0;
            token.remove_prefix(1);
        }
        int axis = -1;
        if (token.size() == 1) {
            const char c = token.front();
            if (c == 'x' || c == 'X')
                axis = 0;
            if (c == 'y' || c == 'Y')
                axis = 1;
            if (c == 'z' || c == 'Z')
                axis = 2;
        }
        if (axis < 0) {
            return make_error(concat("axis permutation ", quoted, ": entry ", std::to_string(j + 1),
                                     " \"", tokens[j],
                                     "\" is not an axis: expected x, y or z with an optional "
                                     "sign, e.g. \"-y\""));
        }
        const auto a = static_cast<std::size_t>(axis);
        if (used_by[a] >= 0) {
            return make_error(concat("axis permutation ", quoted, " names axis ", axis_names[a],
                                     " twice (entries ", std::to_string(used_by[a] + 1), " and ",
                                     std::to_string(j + 1),
                                     "): each of x, y, z must appear exactly once"));
        }
        used_by[a] = static_cast<int>(j);
        axes(axis, static_cast<Eigen::Index>(j)) = sign;
    }
    // A rigid mounting can only rotate the sensor's right-handed axes (METHOD.md §2); a
    // reflection is almost always a sign typed wrongly.
    if (axes.determinant() < 0.0) {
        Eigen::Matrix3d suggestion = axes;
        suggestion.col(2) *= -1.0;
        return make_error(concat("axis permutation ", quoted,
                                 " is a mirror image (left-handed): a mounting can only rotate "
                                 "the sensor's right-handed axes; change the sign of one entry, "
                                 "e.g. \"",
                                 format_axis_permutation(suggestion), "\""));
    }
    return axes;
}

std::string format_axis_permutation(const Eigen::Matrix3d& axes) {
    std::string out;
    for (Eigen::Index j = 0; j < 3; ++j) {
        Eigen::Index row = 0;
        axes.col(j).cwiseAbs().maxCoeff(&row);
        if (j > 0) {
            out += ',';
        }
        if (axes(row, j) < 0.0) {
            out += '-';
        }
        out += axis_names[static_cast<std::size_t>(row)];
    }
    return out;
}

Eigen::Vector3d nominal_axis_accelerations(const Mounting& mounting) {
    return mounting_matrix(mounting).transpose() * Eigen::Vector3d::UnitZ();
}

} // namespace triaxcal::engine
