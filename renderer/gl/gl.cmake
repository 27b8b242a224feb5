# renderer/gl
