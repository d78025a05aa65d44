// FillPass: one flat translucent colour; the stencil decides where.
uniform vec4 u_colour;  // straight alpha
out vec4 o_colour;

void main() { o_colour = premultiply(u_colour); }
