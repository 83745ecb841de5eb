survey dev/huge-xy.dev
