struct Link {
  virtual double length(double q) const { return 2 * q; }
};
void f(const Link& link, double q, double& y) { y = link.length(q); }
