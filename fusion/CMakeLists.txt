# fusion/bsp: the BSP of the volumes' boxes (GL-free, easel_fusion_bsp).
add_subdirectory(bsp)
# fusion/render: the fused multi-volume renderer on the BSP (easel_fusion_cpu, easel_fusion).
add_subdirectory(render)
# fusion/abuffer: hybrid volumes + translucent meshes through an A-buffer (easel_abuffer_cpu,
# easel_abuffer).
add_subdirectory(abuffer)
