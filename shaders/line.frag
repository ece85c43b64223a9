#version 330 core
in vec4 segment_color;
out vec4 fragment;
void main() { fragment = segment_color; }
