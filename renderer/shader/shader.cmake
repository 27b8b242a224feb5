# renderer/shader
