# fusion/bsp: the BSP of the volumes' boxes (GL-free, easel_fusion_bsp).
add_subdirectory(bsp)
# fusion/render: the fused multi-volume renderer on the BSP (easel_fusion_cpu, easel_fusion).
add_subdirectory(render)
