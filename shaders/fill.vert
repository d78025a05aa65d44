// FillPass: polygon vertices straight from the vertex buffer (x, y; t unused).
layout(location = 0) in vec2 a_position;

void main() { gl_Position = pixelsToClip(worldToPixels(a_position)); }
