// SPDX-License-Identifier: MIT
// Body shapes and their lattice filling. A new shape is one subclass plus one line in makeShape.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace crater {

// Particles that fill a shape: positions and the area (per unit depth) each one represents.
struct LatticeFill {
  std::vector<Eigen::Vector2d> positions;
  std::vector<double> areas;
  Eigen::Vector2d spacing{0, 0};  // lattice spacing actually used along x and y
};

class Shape {
 public:
  virtual ~Shape() = default;
  virtual std::string kind() const = 0;
  virtual bool contains(const Eigen::Vector2d& point) const = 0;
  virtual double area() const = 0;
  virtual Eigen::AlignedBox2d bounds() const = 0;
  // Square lattice of nominal spacing d filling the shape.
  virtual LatticeFill fill(double spacing) const = 0;
  // The same lattice translated by `offset` (scene key resolution.lattice_offset), the shape carved
  // from it: particles whose cells' centres lie inside. Zero offset: exactly fill(spacing). The
  // default carves the square lattice centred on the bounding box (a disc's own lattice).
  virtual LatticeFill fillShifted(double spacing, const Eigen::Vector2d& offset) const;
};

// Disc: lattice symmetric about the centre, cells of d x d whose centres lie inside.
class Disc final : public Shape {
 public:
  Disc(Eigen::Vector2d centre, double radius) : centre_(centre), radius_(radius) {}
  std::string kind() const override { return "disc"; }
  bool contains(const Eigen::Vector2d& point) const override;
  double area() const override;
  Eigen::AlignedBox2d bounds() const override;
  LatticeFill fill(double spacing) const override;
  const Eigen::Vector2d& centre() const { return centre_; }
  double radius() const { return radius_; }

 private:
  Eigen::Vector2d centre_;
  double radius_;
};

// Ring (annulus): the disc's lattice (symmetric about the centre), cells whose centres lie
// between the inner and the outer radius.
class Ring final : public Shape {
 public:
  Ring(Eigen::Vector2d centre, double inner_radius, double outer_radius)
      : centre_(centre), inner_radius_(inner_radius), outer_radius_(outer_radius) {}
  std::string kind() const override { return "ring"; }
  bool contains(const Eigen::Vector2d& point) const override;
  double area() const override;
  Eigen::AlignedBox2d bounds() const override;
  LatticeFill fill(double spacing) const override;

 private:
  Eigen::Vector2d centre_;
  double inner_radius_, outer_radius_;
};

// Axis-aligned rectangle: the lattice spacing along each axis is adjusted (n = round(L/d) cells)
// so that the represented extent is exactly the rectangle's, not a lattice rounding of it.
class Rectangle final : public Shape {
 public:
  Rectangle(Eigen::Vector2d lo, Eigen::Vector2d hi) : lo_(lo), hi_(hi) {}
  std::string kind() const override { return "rectangle"; }
  bool contains(const Eigen::Vector2d& point) const override;
  double area() const override;
  Eigen::AlignedBox2d bounds() const override;
  LatticeFill fill(double spacing) const override;
  // Its own per-axis spacing, translated by the offset modulo that spacing: same count and spacing.
  LatticeFill fillShifted(double spacing, const Eigen::Vector2d& offset) const override;

 private:
  Eigen::Vector2d lo_, hi_;
};

// Builds a shape from its JSON ({"type": "disc", "centre": ..., "radius": ...}); InputError on bad input.
std::shared_ptr<const Shape> makeShape(const nlohmann::json& node, const std::string& file, const std::string& path);

}  // namespace crater
