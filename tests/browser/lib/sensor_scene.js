// The small scene the sensor tests share (ours): a sensor's isActive, through a BooleanFilter
// and two IntegerTriggers, picks a Switch's red box while it is active and its green box
// otherwise (green before any event). `sensor`: the sensor's element, DEF'd `def`.
export function sensorSwitchScene(sensor, def) {
  return `<?xml version="1.0" encoding="UTF-8"?>
<X3D profile='Immersive' version='3.3'><Scene>
<Background skyColor='0 0 0.4'/><Viewpoint position='0 0 10'/>
${sensor}
<BooleanFilter DEF='F'/>
<IntegerTrigger DEF='RED' integerKey='0'/><IntegerTrigger DEF='GREEN' integerKey='1'/>
<Switch DEF='S' whichChoice='1'>
<Shape><Appearance><Material diffuseColor='1 0 0' emissiveColor='0.5 0 0'/></Appearance><Box size='3 3 3'/></Shape>
<Shape><Appearance><Material diffuseColor='0 1 0' emissiveColor='0 0.5 0'/></Appearance><Box size='3 3 3'/></Shape>
</Switch>
<ROUTE fromNode='${def}' fromField='isActive' toNode='F' toField='set_boolean'/>
<ROUTE fromNode='F' fromField='inputTrue' toNode='RED' toField='set_boolean'/>
<ROUTE fromNode='F' fromField='inputNegate' toNode='GREEN' toField='set_boolean'/>
<ROUTE fromNode='RED' fromField='triggerValue' toNode='S' toField='whichChoice'/>
<ROUTE fromNode='GREEN' fromField='triggerValue' toNode='S' toField='whichChoice'/>
</Scene></X3D>`;
}
