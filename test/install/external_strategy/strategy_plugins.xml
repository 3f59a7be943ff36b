<library path="lib/libexternal_strategy">
  <class name="external_strategy/nearest" type="external_strategy::NearestStrategy"
         base_class_type="tmrrt::assigner::AssignmentStrategy">
    <description>explore_lite's choice on every robot, as a strategy of another package.</description>
  </class>
</library>
