<?xml version="1.0"?>
<shader version="1" dialect="glsl" stage="fragment" entry="main" glsl-version="110">
    <global>
    </function>
</shader>
